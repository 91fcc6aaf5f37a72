// A simulation config file read in full: TOML parsed (with --set overrides), the definition
// filled in, unknown keys refused, and every InputError located in the file (file name, and the
// line of the key it names where that key can be found).
#pragma once

#include <string>
#include <vector>

#include "graintwin/core/config.h"
#include "graintwin/core/error.h"
#include "graintwin/sim/simulation_def.h"

namespace graintwin::sim {

struct SimulationConfig {
  ConfigTable root;   // the parsed file, for locating later errors
  SimulationDef def;  // the resolved definition
  std::string path;   // the file as given
  std::string text;   // its text, verbatim
};

// Reads `path`; `overrides` are "dotted.key=value" (the CLI's --set). Throws InputError.
SimulationConfig loadSimulationConfig(const std::string& path,
                                      const std::vector<std::string>& overrides = {});

// `error` with its file set to `root`'s file when missing and its line looked up from its
// dotted key ("simulation.dt_s", "fill[0].material") when unknown.
InputError locateInConfig(const InputError& error, const ConfigTable& root);

}  // namespace graintwin::sim
