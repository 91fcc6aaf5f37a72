// Progress of the twin's and make-synthetic's rig runs on stderr, drawn as `graintwin sim`'s rig
// runs draw theirs (progress_line.h): one line naming the phase and its own share ("sim: fill
// 40.0 % (t = 0.12 s of 0.3 s), ..."; with several replicates the phase names them: "sim:
// replicates 1-2 of 8: slump 12.5 % ..."), and a line when a phase ends ("twin: fill ended at
// t = 0.24 s, step 12000").
#pragma once

#include <functional>
#include <ostream>
#include <string>

#include "graintwin/twin/slump_capture.h"

namespace graintwin::app {

struct PhaseProgressPrinter {
  twin::RunProgress progress;  // for TwinOptions / SyntheticOptions::progress
  std::function<void()> end;   // after the run: ends the last phase's line
};

// `terminal`: the line is updated in place; `who` prefixes the phase-end lines ("twin").
PhaseProgressPrinter phaseProgressPrinter(std::ostream& out, bool terminal, const std::string& who);

}  // namespace graintwin::app
