// ISO-8601 date-times as loggers write them: "2026-03-01T12:00:00.123456Z",
// "2026-03-01 12:00:00,5+01:00". A time without a zone is taken as UTC.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace graintwin::ingest {

// Nanoseconds since 1970-01-01T00:00:00Z, or nullopt when `text` is not an ISO-8601 date-time
// (date, 'T' or a space, hh:mm:ss, optional fraction with '.' or ',' up to 9 digits, optional
// 'Z' or +hh:mm / -hh:mm / +hhmm / +hh). Leap seconds (ss = 60) and years outside
// 1678-2261 (the range of int64 nanoseconds) are refused.
std::optional<std::int64_t> parseIso8601Ns(std::string_view text);

// True when `text` starts like an ISO-8601 date ("dddd-dd-dd"), for column sniffing.
bool looksLikeIso8601(std::string_view text);

// Days since 1970-01-01 of a proleptic Gregorian date (Howard Hinnant's algorithm).
std::int64_t daysFromCivil(std::int64_t year, unsigned month, unsigned day);

}  // namespace graintwin::ingest
