#include "output_directory.h"

#include <filesystem>
#include <iostream>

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
  removeEarlierRunMarkers(path);
}

namespace {

OutputFolderLock warnedIfUnlocked(OutputFolderLock lock) {
  if (!lock.held()) std::cerr << "warning: " << lock.warning() << "\n";
  return lock;
}

}  // namespace

OutputFolderLock lockOutputFolder(const std::string& path, const std::string& option) {
  sim::checkOutputDirectory(path, option);
  return warnedIfUnlocked(OutputFolderLock::inFolder(path, option));
}

OutputFolderLock lockOutputTarget(const std::string& path, const std::string& option) {
  sim::checkOutputDirectory(path, option);
  return warnedIfUnlocked(OutputFolderLock::beside(path, option));
}

const std::vector<std::string>& runMarkerFiles() {
  static const std::vector<std::string> names{"summary.json", "metrics.json", "report.html",
                                              "index.html"};
  return names;
}

void removeEarlierRunMarkers(const std::string& folder) {
  for (const auto& name : runMarkerFiles()) {
    const fs::path marker = fs::path(folder) / name;
    std::error_code ec;
    if (!fs::remove(marker, ec) && ec && fs::exists(marker))
      throw Error("cannot remove the earlier run's " + marker.string() + ": " + ec.message(),
                  GT_CODE_LOCATION);
  }
}

}  // namespace graintwin::app
