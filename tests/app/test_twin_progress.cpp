// app/twin_progress.h: the twin's and make-synthetic's progress names the phase and shows its own
// share (not the share of the whole run), and, with several replicates, which ones run.
#include <catch2/catch.hpp>

#include <sstream>

#include "twin_progress.h"

using namespace graintwin::app;

TEST_CASE("twin progress shows the phase, its own share and the replicates", "[app][progress]") {
  std::ostringstream out;
  const PhaseProgressPrinter p = phaseProgressPrinter(out, true, "twin");
  // A fill of 0.5 s at most that came to rest at 0.25 s, then a slump of at most 1 s from there.
  p.progress("replicates 1-2 of 4: fill", 0.0, 0.1, 1000, 0.5);
  p.progress("replicates 1-2 of 4: fill", 0.0, 0.25, 2500, 0.5);
  p.progress("replicates 1-2 of 4: slump", 0.25, 0.5, 5000, 1.25);
  p.end();
  const std::string text = out.str();
  INFO(text);
  // The fill's line at its end: 0.25 s of 0.5 s is 50 % of the fill.
  CHECK_THAT(text, Catch::Contains("sim: replicates 1-2 of 4: fill  50.0 % (t = 0.25 s of 0.5 s), "
                                   "2500 steps"));
  CHECK_THAT(text,
             Catch::Contains("twin: replicates 1-2 of 4: fill ended at t = 0.25 s, step 2500"));
  // The slump's share counts from the release: 0.25 s of its 1 s, not 0.5 s of 1.25 s.
  CHECK_THAT(text,
             Catch::Contains("sim: replicates 1-2 of 4: slump  25.0 % (t = 0.5 s of 1.25 s)"));
  CHECK_THAT(text, Catch::Contains("twin: replicates 1-2 of 4: slump ended at t = 0.5 s"));
}

TEST_CASE("twin progress off a terminal notes each phase's end", "[app][progress]") {
  std::ostringstream out;
  const PhaseProgressPrinter p = phaseProgressPrinter(out, false, "make-synthetic");
  p.progress("fill", 0.0, 0.2, 100, 0.5);
  p.progress("discharge", 0.2, 0.3, 200, 2.2);
  p.end();
  p.end();  // a second end adds nothing
  CHECK(out.str() ==
        "make-synthetic: fill ended at t = 0.2 s, step 100\n"
        "make-synthetic: discharge ended at t = 0.3 s, step 200\n");
}
