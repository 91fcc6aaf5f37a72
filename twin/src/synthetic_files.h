// What both synthetic recordings (slump and hopper) write beside their data.
#pragma once

#include <string>
#include <vector>

namespace graintwin::twin {

// The rig or material file as run: the file with its routed overrides ("rig:..." or
// "material:..." as `prefix` says) applied, as TOML text.
std::string resolvedToml(const std::string& path, const std::vector<std::string>& routed,
                         const std::string& prefix);

}  // namespace graintwin::twin
