#include "twin_progress.h"

#include <memory>
#include <sstream>

#include "progress_line.h"

namespace graintwin::app {

namespace {

struct PrinterState {
  PrinterState(std::ostream& out, bool terminal) : line(out, terminal, 0) {}
  ProgressLine line;
  std::string phase;  // the phase of the last report ("" before the first)
  double time = 0;    // s, at the last report
  long long steps = 0;

  // The previous phase's line ended and its end noted.
  void endPhase(const std::string& who) {
    if (phase.empty()) return;
    line.finish(time, steps);
    std::ostringstream m;
    m << who << ": " << phase << " ended at t = " << time << " s, step " << steps;
    line.note(m.str());
    phase.clear();
  }
};

}  // namespace

PhaseProgressPrinter phaseProgressPrinter(std::ostream& out, bool terminal,
                                          const std::string& who) {
  auto st = std::make_shared<PrinterState>(out, terminal);
  PhaseProgressPrinter p;
  p.progress = [st, who](const std::string& phase, double start, double t, long long steps,
                         double aim) {
    if (phase != st->phase) st->endPhase(who);
    st->line.setPhase(phase, start, aim, t, steps);
    st->line.update(t, steps);
    st->phase = phase;
    st->time = t;
    st->steps = steps;
  };
  p.end = [st, who] { st->endPhase(who); };
  return p;
}

}  // namespace graintwin::app
