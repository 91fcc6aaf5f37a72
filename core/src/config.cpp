#include "graintwin/core/config.h"

#include <cmath>
#include <sstream>
#include <toml++/toml.h>

namespace graintwin {

struct ConfigTable::Shared {
  toml::table root;
  std::string file;
  // Keys asked for, per visited table (keyed by the table's address), with its dotted path.
  std::map<const toml::table*, std::pair<std::string, std::set<std::string, std::less<>>>> known;
};

namespace {

std::string formatNumber(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

const char* typeName(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    default: return "nothing";
  }
}

// The source name of a value given on the command line: "--set KEY=VALUE (overriding FILE)".
std::string overrideSource(const std::string& assignment, const std::string& file) {
  return "--set " + assignment + " (overriding " + file + ")";
}

InputLocation nodeLocation(const toml::node& node, const std::string& file, std::string key) {
  const auto& src = node.source();
  if (src.path && src.path->rfind("--set ", 0) == 0)  // a --set value: no line of the file
    return InputLocation{*src.path, 0, 0, std::move(key)};
  InputLocation loc{file, 0, 0, std::move(key)};
  if (src.begin.line > 0) {
    loc.line = static_cast<int>(src.begin.line);
    loc.column = static_cast<int>(src.begin.column);
  }
  return loc;
}

// Finds every table path in `table` holding `key`, for bare --set keys.
void findKey(const toml::table& table, std::string_view key, const std::string& prefix,
             std::vector<std::string>& found) {
  for (const auto& [k, v] : table) {
    const std::string path = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (k.str() == key && !v.is_table()) found.push_back(path);
    if (const auto* sub = v.as_table()) findKey(*sub, key, path, found);
  }
}

void applyOverride(toml::table& root, const std::string& file, const std::string& assignment) {
  const InputLocation where{"--set", 0, 0, assignment};
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    GT_INPUT_ERROR(where, "expected key=value (for example mu_r=0.05)");
  std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);

  if (key.find('.') == std::string::npos && !root.contains(key)) {
    std::vector<std::string> found;
    findKey(root, key, "", found);
    if (found.empty())
      GT_INPUT_ERROR(where, "no key '" + key + "' in " + file + " to override");
    if (found.size() > 1) {
      std::string list;
      for (const auto& f : found) list += (list.empty() ? "" : ", ") + f;
      GT_INPUT_ERROR(where, "key '" + key + "' is ambiguous; use one of: " + list);
    }
    key = found.front();
  }

  // Parse the value as TOML; anything that is not a TOML value is taken as a string. Its
  // source is the --set argument, so that errors about the value name it (nodeLocation).
  const std::string source = overrideSource(assignment, file);
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value, source);
  } catch (const toml::parse_error&) {
    std::ostringstream quoted;
    quoted << toml::value<std::string>(value);
    parsed = toml::parse("v = " + quoted.str(), source);
  }

  toml::table* table = &root;
  std::string_view rest = key;
  while (true) {
    const auto dot = rest.find('.');
    if (dot == std::string_view::npos) break;
    const std::string part(rest.substr(0, dot));
    auto* next = (*table)[part].as_table();
    if (!next) GT_INPUT_ERROR(where, "'" + part + "' is not a table in " + file);
    table = next;
    rest = rest.substr(dot + 1);
  }
  // Moved, not copied: toml++ keeps a node's source only when it is moved.
  table->insert_or_assign(std::string(rest), std::move(*parsed.get("v")));
}

}  // namespace

// The toml++-typed helpers, kept out of the public header.
struct ConfigTable::Access {
  static const toml::table& table(const ConfigTable& c) {
    return *static_cast<const toml::table*>(c.table_);
  }
  static const toml::node* find(const ConfigTable& c, std::string_view key) {
    c.markKnown(key);
    return table(c).get(key);
  }
  static const toml::node& require(const ConfigTable& c, std::string_view key) {
    const toml::node* node = find(c, key);
    if (!node) c.fail(key, "required key is missing");
    return *node;
  }
  static InputLocation where(const ConfigTable& c, const toml::node& node, std::string_view key) {
    return nodeLocation(node, c.file(), c.keyPath(key));
  }
  static double number(const ConfigTable& c, const toml::node& node, std::string_view key,
                       Range range) {
    double v;
    if (const auto* f = node.as_floating_point()) {
      v = f->get();
    } else if (const auto* i = node.as_integer()) {
      v = static_cast<double>(i->get());
    } else {
      GT_INPUT_ERROR(where(c, node, key), std::string("expected a number, found ") + typeName(node));
    }
    if (!std::isfinite(v)) GT_INPUT_ERROR(where(c, node, key), "expected a finite number");
    if (!range.contains(v))
      GT_INPUT_ERROR(where(c, node, key),
                     "value " + formatNumber(v) + " is out of range; valid range " + range.describe());
    return v;
  }
  static const toml::array& array(const ConfigTable& c, const toml::node& node, std::string_view key) {
    const auto* arr = node.as_array();
    if (!arr) GT_INPUT_ERROR(where(c, node, key), std::string("expected an array, found ") + typeName(node));
    return *arr;
  }
};

bool Range::contains(double v) const {
  const bool above = lo_inclusive ? v >= lo : v > lo;
  const bool below = hi_inclusive ? v <= hi : v < hi;
  return above && below;
}

std::string Range::describe() const {
  return std::string(lo_inclusive && std::isfinite(lo) ? "[" : "(") + formatNumber(lo) + ", " +
         formatNumber(hi) + (hi_inclusive && std::isfinite(hi) ? "]" : ")");
}

ConfigTable::ConfigTable(std::shared_ptr<Shared> shared, const void* table, std::string prefix)
    : shared_(std::move(shared)), table_(table), prefix_(std::move(prefix)) {
  shared_->known.try_emplace(static_cast<const toml::table*>(table_), prefix_,
                             std::set<std::string, std::less<>>{});
}

ConfigTable ConfigTable::fromFile(const std::string& path, const std::vector<std::string>& overrides) {
  auto shared = std::make_shared<Shared>();
  shared->file = path;
  try {
    shared->root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto& src = e.source();
    InputLocation loc{path, static_cast<int>(src.begin.line), static_cast<int>(src.begin.column), ""};
    std::string what(e.description());
    if (what.find("File could not be opened") != std::string::npos || src.begin.line == 0) {
      loc.line = loc.column = 0;
      GT_INPUT_ERROR(loc, "cannot read the file (" + what + ")");
    }
    GT_INPUT_ERROR(loc, "invalid TOML: " + what);
  }
  for (const auto& o : overrides) applyOverride(shared->root, path, o);
  const void* root = &shared->root;
  return ConfigTable(std::move(shared), root, "");
}

ConfigTable ConfigTable::fromString(std::string_view text, const std::string& source_name) {
  auto shared = std::make_shared<Shared>();
  shared->file = source_name;
  try {
    shared->root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    const auto& src = e.source();
    GT_INPUT_ERROR((InputLocation{source_name, static_cast<int>(src.begin.line),
                                  static_cast<int>(src.begin.column), ""}),
                   "invalid TOML: " + std::string(e.description()));
  }
  const void* root = &shared->root;
  return ConfigTable(std::move(shared), root, "");
}

void ConfigTable::markKnown(std::string_view key) const {
  shared_->known[static_cast<const toml::table*>(table_)].second.emplace(key);
}

bool ConfigTable::contains(std::string_view key) const { return Access::find(*this, key) != nullptr; }

double ConfigTable::number(std::string_view key, Range range) const {
  return Access::number(*this, Access::require(*this, key), key, range);
}

double ConfigTable::number(std::string_view key, double fallback, Range range) const {
  const toml::node* node = Access::find(*this, key);
  return node ? Access::number(*this, *node, key, range) : fallback;
}

long long ConfigTable::integer(std::string_view key, Range range) const {
  const toml::node& node = Access::require(*this, key);
  const auto* i = node.as_integer();
  if (!i) GT_INPUT_ERROR(Access::where(*this, node, key), std::string("expected an integer, found ") + typeName(node));
  const long long v = i->get();
  if (!range.contains(static_cast<double>(v)))
    GT_INPUT_ERROR(Access::where(*this, node, key),
                   "value " + std::to_string(v) + " is out of range; valid range " + range.describe());
  return v;
}

long long ConfigTable::integer(std::string_view key, long long fallback, Range range) const {
  return Access::find(*this, key) ? integer(key, range) : fallback;
}

bool ConfigTable::boolean(std::string_view key, bool fallback) const {
  const toml::node* node = Access::find(*this, key);
  if (!node) return fallback;
  const auto* b = node->as_boolean();
  if (!b) GT_INPUT_ERROR(Access::where(*this, *node, key), std::string("expected true or false, found ") + typeName(*node));
  return b->get();
}

std::string ConfigTable::string(std::string_view key) const {
  const toml::node& node = Access::require(*this, key);
  const auto* s = node.as_string();
  if (!s) GT_INPUT_ERROR(Access::where(*this, node, key), std::string("expected a string, found ") + typeName(node));
  return s->get();
}

std::string ConfigTable::string(std::string_view key, const std::string& fallback) const {
  return Access::find(*this, key) ? string(key) : fallback;
}

std::string ConfigTable::choice(std::string_view key, const std::vector<std::string>& allowed) const {
  const std::string v = string(key);
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "'" : ", '") + a + "'";
  fail(key, "unknown value '" + v + "'; expected one of " + list);
}

std::string ConfigTable::choice(std::string_view key, const std::string& fallback,
                                const std::vector<std::string>& allowed) const {
  return Access::find(*this, key) ? choice(key, allowed) : fallback;
}

std::vector<double> ConfigTable::numbers(std::string_view key, Range range) const {
  const toml::node& node = Access::require(*this, key);
  std::vector<double> out;
  for (const auto& element : Access::array(*this, node, key))
    out.push_back(Access::number(*this, element, key, range));
  return out;
}

std::vector<std::string> ConfigTable::strings(std::string_view key) const {
  const toml::node& node = Access::require(*this, key);
  std::vector<std::string> out;
  for (const auto& element : Access::array(*this, node, key)) {
    const auto* s = element.as_string();
    if (!s) GT_INPUT_ERROR(Access::where(*this, element, key), std::string("expected a string, found ") + typeName(element));
    out.push_back(s->get());
  }
  return out;
}

Vec3 ConfigTable::vec3(std::string_view key, Range range) const {
  const std::vector<double> v = numbers(key, range);
  if (v.size() != 3)
    GT_INPUT_ERROR(locate(key), "expected 3 numbers [x, y, z], found " + std::to_string(v.size()));
  return {v[0], v[1], v[2]};
}

Vec3 ConfigTable::vec3(std::string_view key, Vec3 fallback, Range range) const {
  return Access::find(*this, key) ? vec3(key, range) : fallback;
}

ConfigTable ConfigTable::table(std::string_view key) const {
  const toml::node& node = Access::require(*this, key);
  const auto* t = node.as_table();
  if (!t) GT_INPUT_ERROR(Access::where(*this, node, key), std::string("expected a table, found ") + typeName(node));
  return ConfigTable(shared_, t, keyPath(key));
}

std::optional<ConfigTable> ConfigTable::optionalTable(std::string_view key) const {
  if (!Access::find(*this, key)) return std::nullopt;
  return table(key);
}

std::vector<ConfigTable> ConfigTable::tables(std::string_view key) const {
  const toml::node* node = Access::find(*this, key);
  std::vector<ConfigTable> out;
  if (!node) return out;
  const auto& arr = Access::array(*this, *node, key);
  for (size_t i = 0; i < arr.size(); ++i) {
    const auto* t = arr[i].as_table();
    const std::string path = keyPath(key) + "[" + std::to_string(i) + "]";
    if (!t) GT_INPUT_ERROR(nodeLocation(arr[i], file(), path), std::string("expected a table, found ") + typeName(arr[i]));
    out.push_back(ConfigTable(shared_, t, path));
  }
  return out;
}

void ConfigTable::finish() const {
  for (const auto& [table, entry] : shared_->known) {
    const auto& [prefix, known] = entry;
    for (const auto& [k, v] : *table) {
      if (known.count(k.str())) continue;
      std::string list;
      for (const auto& name : known) list += (list.empty() ? "" : ", ") + name;
      const std::string path = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      GT_INPUT_ERROR(nodeLocation(v, file(), path),
                     "unknown key" + (list.empty() ? std::string() : "; valid keys here: " + list));
    }
  }
}

InputLocation ConfigTable::locate(std::string_view key) const {
  if (const toml::node* node = Access::table(*this).get(key))
    return nodeLocation(*node, file(), keyPath(key));
  InputLocation loc = locate();
  loc.key = keyPath(key);
  return loc;
}

InputLocation ConfigTable::locate() const {
  return nodeLocation(Access::table(*this), file(), prefix_);
}

void ConfigTable::fail(std::string_view key, const std::string& message) const {
  GT_INPUT_ERROR(locate(key), message);
}

const std::string& ConfigTable::file() const { return shared_->file; }

std::string ConfigTable::keyPath(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

std::vector<std::string> ConfigTable::keys() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : Access::table(*this)) out.emplace_back(k.str());
  return out;
}

std::string ConfigTable::toToml() const {
  std::ostringstream s;
  s << toml::toml_formatter{Access::table(*this)};
  return s.str();
}

}  // namespace graintwin
