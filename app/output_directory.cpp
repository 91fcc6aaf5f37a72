#include "output_directory.h"

#include <filesystem>

#include "graintwin/core/error.h"
#include "graintwin/sim/output/run_outputs.h"

namespace graintwin::app {

namespace fs = std::filesystem;

void createOutputDirectory(const std::string& path, const std::string& option) {
  sim::checkOutputDirectory(path, option);
  std::error_code ec;
  if (!fs::create_directories(path, ec) && ec)
    GT_INPUT_ERROR((InputLocation{"", 0, 0, option}),
                   "cannot create the output folder '" + path + "': " + ec.message());
}

}  // namespace graintwin::app
