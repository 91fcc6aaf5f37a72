// The output folder of a command (-o OUTDIR): refused with InputError naming the option and the
// path (exit code 2) when it cannot be one, rather than failing in std::filesystem (exit 1).
#pragma once

#include <string>

namespace graintwin::app {

// Creates the output folder `path` given to `option` (and its parents) when missing, after
// sim::checkOutputDirectory (which refuses a path that is, or lies below, something other than
// a folder; call it alone to check before a long run).
void createOutputDirectory(const std::string& path, const std::string& option = "--output");

}  // namespace graintwin::app
