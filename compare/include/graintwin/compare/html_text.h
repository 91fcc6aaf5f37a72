// Text for HTML: escaping and base64 (for data URIs).
#pragma once

#include <string>
#include <string_view>

namespace graintwin::compare {

// & < > " ' replaced by entities: safe in element content and in quoted attributes.
std::string htmlEscape(std::string_view text);

// RFC 4648 base64 with padding.
std::string base64Encode(std::string_view bytes);

}  // namespace graintwin::compare
