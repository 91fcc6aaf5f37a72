// TOML configuration access with located errors.
//
// Every accessor records the key as known; ConfigTable::finish() on the root then refuses any
// key in any visited table that no accessor asked for ("unknown key"). Values outside their
// valid Range are refused with the range. Errors name the file, line, column and dotted key.
//
//   auto cfg = ConfigTable::fromFile("run.toml");
//   double dt = cfg.table("time").number("dt_s", Range::positive());
//   cfg.finish();
#pragma once

#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "graintwin/core/error.h"
#include "graintwin/core/vec3.h"

namespace graintwin {

// An interval of valid values, printed in interval notation: "(0, 1]".
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_inclusive = true;
  bool hi_inclusive = true;

  bool contains(double v) const;
  std::string describe() const;

  static Range any() { return {}; }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), false, true}; }
  static Range nonNegative() { return {0.0, std::numeric_limits<double>::infinity(), true, true}; }
  static Range closed(double a, double b) { return {a, b, true, true}; }
  static Range leftOpen(double a, double b) { return {a, b, false, true}; }   // (a, b]
  static Range rightOpen(double a, double b) { return {a, b, true, false}; }  // [a, b)
  static Range open(double a, double b) { return {a, b, false, false}; }
};

class ConfigTable {
 public:
  // Parses a TOML file. `overrides` are "dotted.key=value" strings (the CLI's --set) applied
  // before any access; a key without a dot that is not at the root is looked up in all
  // sub-tables and must match exactly one.
  static ConfigTable fromFile(const std::string& path, const std::vector<std::string>& overrides = {});
  // Parses TOML text; `source_name` stands in for the file name in errors.
  static ConfigTable fromString(std::string_view text, const std::string& source_name);

  bool contains(std::string_view key) const;

  double number(std::string_view key, Range range) const;
  double number(std::string_view key, double fallback, Range range) const;
  long long integer(std::string_view key, Range range) const;
  long long integer(std::string_view key, long long fallback, Range range) const;
  bool boolean(std::string_view key, bool fallback) const;
  std::string string(std::string_view key) const;
  std::string string(std::string_view key, const std::string& fallback) const;
  // A string that must be one of `allowed`; the error lists them.
  std::string choice(std::string_view key, const std::string& fallback,
                     const std::vector<std::string>& allowed) const;
  std::string choice(std::string_view key, const std::vector<std::string>& allowed) const;
  // [x, y, z]; each component checked against `range`.
  Vec3 vec3(std::string_view key, Range range = Range::any()) const;
  Vec3 vec3(std::string_view key, Vec3 fallback, Range range = Range::any()) const;
  std::vector<double> numbers(std::string_view key, Range range = Range::any()) const;
  std::vector<std::string> strings(std::string_view key) const;

  ConfigTable table(std::string_view key) const;
  std::optional<ConfigTable> optionalTable(std::string_view key) const;
  // An array of tables ([[key]]); empty when absent.
  std::vector<ConfigTable> tables(std::string_view key) const;

  // Refuses unknown keys in every table visited from this root (call once, on the root).
  void finish() const;

  // Where `key` is (its value's line and column if present, else this table's).
  InputLocation locate(std::string_view key) const;
  // Where this table starts.
  InputLocation locate() const;
  // Throws an InputError at `key` with `message`.
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;

  const std::string& file() const;
  // Dotted path of this table ("" for the root) and of a key in it.
  const std::string& path() const { return prefix_; }
  std::string keyPath(std::string_view key) const;
  // The keys present in this table, in file order where known.
  std::vector<std::string> keys() const;
  // The table as TOML text (for writing the resolved config into outputs).
  std::string toToml() const;

 private:
  struct Shared;
  struct Access;  // the toml++-typed helpers, defined in config.cpp
  ConfigTable(std::shared_ptr<Shared> shared, const void* table, std::string prefix);
  void markKnown(std::string_view key) const;

  std::shared_ptr<Shared> shared_;
  const void* table_ = nullptr;  // a toml::table owned by shared_
  std::string prefix_;
};

}  // namespace graintwin
