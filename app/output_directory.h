// The output folder of a command (-o OUTDIR): refused with InputError naming the option and the
// path (exit code 2) when it cannot be one, rather than failing in std::filesystem (exit 1); one
// run per folder (core's OutputFolderLock); no earlier run's summary left beside this run's files.
#pragma once

#include <string>
#include <vector>

#include "graintwin/core/output_folder_lock.h"

namespace graintwin::app {

// Creates the output folder `path` given to `option` (and its parents) when missing, after
// sim::checkOutputDirectory (which refuses a path that is, or lies below, something other than
// a folder; call it alone to check before a long run), and removes the files that vouch for an
// earlier, finished run there (removeEarlierRunMarkers): call it when this run is about to write.
void createOutputDirectory(const std::string& path, const std::string& option = "--output");

// Takes the output folder for this run, first thing in a command: checks it as
// createOutputDirectory does, creates it, and locks it (PATH/.graintwin.lock); a folder another
// run holds is refused with exit code 2 naming its pid. Prints a warning when the file system
// cannot lock. Keep the lock until the run's last file is written.
OutputFolderLock lockOutputFolder(const std::string& path, const std::string& option = "--output");
// The same for a target folder that is written elsewhere and renamed into place as a whole
// (make-synthetic): the lock file is PARENT/.NAME.graintwin.lock.
OutputFolderLock lockOutputTarget(const std::string& path, const std::string& option = "--output");

// The files whose presence says a run in the folder completed: summary.json (sim, rigs),
// metrics.json, report.html and index.html (twin).
const std::vector<std::string>& runMarkerFiles();
// Removes runMarkerFiles() from `folder`, so that a run that stops before writing its own never
// leaves an earlier run's beside its files (docs/outputs.md). Throws Error when one cannot go.
void removeEarlierRunMarkers(const std::string& folder);

}  // namespace graintwin::app
