#include "graintwin/sim/config_file.h"

#include <charconv>
#include <fstream>
#include <optional>
#include <sstream>

#include "graintwin/sim/scene_config.h"

namespace graintwin::sim {

namespace {

struct KeySegment {
  std::string name;
  std::optional<size_t> index;  // "fill[2]"
};

// The key's segments, or nullopt when an index is not a number ("a[x]", "a[]", an index
// beyond size_t: keys from --set are the user's text).
std::optional<std::vector<KeySegment>> splitKey(const std::string& key) {
  std::vector<KeySegment> segments;
  std::stringstream in(key);
  std::string part;
  while (std::getline(in, part, '.')) {
    KeySegment s{part, std::nullopt};
    const size_t open = part.find('[');
    if (open != std::string::npos && part.back() == ']') {
      s.name = part.substr(0, open);
      const char* first = part.data() + open + 1;
      const char* last = part.data() + part.size() - 1;
      size_t index = 0;
      const auto [end, error] = std::from_chars(first, last, index);
      if (first == last || error != std::errc() || end != last) return std::nullopt;
      s.index = index;
    }
    segments.push_back(s);
  }
  return segments;
}

// Where `key` is in `root`, or nullopt when it cannot be found.
std::optional<InputLocation> findKey(const ConfigTable& root, const std::string& key) {
  const std::optional<std::vector<KeySegment>> split = splitKey(key);
  if (!split) return std::nullopt;
  const std::vector<KeySegment>& segments = *split;
  if (segments.empty() || segments.back().index) return std::nullopt;
  try {
    ConfigTable table = root;
    for (size_t k = 0; k + 1 < segments.size(); ++k) {
      const KeySegment& s = segments[k];
      if (!table.contains(s.name)) return std::nullopt;
      if (!s.index) {
        table = table.table(s.name);
        continue;
      }
      const std::vector<ConfigTable> tables = table.tables(s.name);
      if (*s.index >= tables.size()) return std::nullopt;
      table = tables[*s.index];
    }
    return table.locate(segments.back().name);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}), "cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

InputError locateInConfig(const InputError& error, const ConfigTable& root) {
  InputLocation loc = error.location();
  if (loc.file.empty()) loc.file = root.file();
  if (loc.line == 0 && !loc.key.empty()) {
    if (const auto found = findKey(root, loc.key)) {
      loc.line = found->line;
      loc.column = found->column;
    }
  }
  return InputError(loc, error.detail(), error.codeLocation());
}

SimulationConfig loadSimulationConfig(const std::string& path,
                                      const std::vector<std::string>& overrides) {
  SimulationConfig config{ConfigTable::fromFile(path, overrides), {}, path, {}};
  try {
    config.def = readSimulationDef(config.root);
    config.root.finish();
  } catch (const InputError& e) {
    throw locateInConfig(e, config.root);
  }
  config.text = readText(path);
  return config;
}

}  // namespace graintwin::sim
