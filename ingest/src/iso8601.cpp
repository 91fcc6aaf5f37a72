#include "graintwin/ingest/iso8601.h"

namespace graintwin::ingest {

namespace {

bool digits(std::string_view s, size_t at, size_t n, int& value) {
  if (at + n > s.size()) return false;
  value = 0;
  for (size_t i = at; i < at + n; ++i) {
    if (s[i] < '0' || s[i] > '9') return false;
    value = value * 10 + (s[i] - '0');
  }
  return true;
}

bool leapYear(int y) {
  return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
}

int daysInMonth(int y, int m) {
  static const int days[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && leapYear(y) ? 29 : days[m - 1];
}

}  // namespace

std::int64_t daysFromCivil(std::int64_t y, unsigned m, unsigned d) {
  y -= m <= 2;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<std::int64_t>(doe) - 719468;
}

bool looksLikeIso8601(std::string_view s) {
  int v;
  return digits(s, 0, 4, v) && s.size() > 4 && s[4] == '-' && digits(s, 5, 2, v) && s.size() > 7 &&
         s[7] == '-' && digits(s, 8, 2, v);
}

std::optional<std::int64_t> parseIso8601Ns(std::string_view s) {
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
  if (!looksLikeIso8601(s)) return std::nullopt;
  digits(s, 0, 4, year);
  digits(s, 5, 2, month);
  digits(s, 8, 2, day);
  // int64 nanoseconds since 1970 cover 1677-09-21 to 2262-04-11; refuse years outside.
  if (year < 1678 || year > 2261) return std::nullopt;
  if (month < 1 || month > 12 || day < 1 || day > daysInMonth(year, month)) return std::nullopt;
  if (s.size() < 19 || (s[10] != 'T' && s[10] != 't' && s[10] != ' ')) return std::nullopt;
  if (!digits(s, 11, 2, hour) || s[13] != ':' || !digits(s, 14, 2, minute) || s[16] != ':' ||
      !digits(s, 17, 2, second))
    return std::nullopt;
  if (hour > 23 || minute > 59 || second > 59) return std::nullopt;
  size_t at = 19;
  std::int64_t fraction_ns = 0;
  if (at < s.size() && (s[at] == '.' || s[at] == ',')) {
    ++at;
    int count = 0;
    std::int64_t scale = 100000000;
    while (at < s.size() && s[at] >= '0' && s[at] <= '9') {
      if (++count > 9) return std::nullopt;
      fraction_ns += (s[at] - '0') * scale;
      scale /= 10;
      ++at;
    }
    if (count == 0) return std::nullopt;
  }
  std::int64_t offset_s = 0;
  if (at < s.size()) {
    if (s[at] == 'Z' || s[at] == 'z') {
      ++at;
    } else if (s[at] == '+' || s[at] == '-') {
      const int sign = s[at] == '+' ? 1 : -1;
      int oh, om = 0;
      if (!digits(s, at + 1, 2, oh)) return std::nullopt;
      at += 3;
      if (at < s.size() && s[at] == ':') {
        if (!digits(s, at + 1, 2, om)) return std::nullopt;
        at += 3;
      } else if (at + 2 <= s.size() && digits(s, at, 2, om)) {
        at += 2;
      }
      if (oh > 23 || om > 59) return std::nullopt;
      offset_s = sign * (oh * 3600 + om * 60);
    } else {
      return std::nullopt;
    }
  }
  if (at != s.size()) return std::nullopt;
  const std::int64_t seconds =
      daysFromCivil(year, month, day) * 86400 + hour * 3600 + minute * 60 + second - offset_s;
  return seconds * 1000000000 + fraction_ns;
}

}  // namespace graintwin::ingest
