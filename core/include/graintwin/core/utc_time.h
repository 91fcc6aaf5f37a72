// The current time as an ISO 8601 UTC timestamp ("2026-12-22T10:31:02Z"), for what outputs
// record of when they were made.
#pragma once

#include <string>

namespace graintwin {

std::string utcTimestampNow();

}  // namespace graintwin
