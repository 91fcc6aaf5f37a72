#include "graintwin/twin/slump_capture.h"

#include <memory>

#include "graintwin/sim/rigs/slump_scene.h"
#include "graintwin/sim/simulation.h"

namespace graintwin::twin {

namespace {

SphereFrame frameOf(const sim::Simulation& s, double release_time) {
  const sim::ParticleArrays& p = s.particles();
  SphereFrame f;
  f.time = s.time();
  f.time_after_release = s.time() - release_time;
  f.centre = p.position;
  f.radius = p.radius;
  f.id = p.id;
  f.frozen.resize(p.size());
  for (size_t i = 0; i < p.size(); ++i) f.frozen[i] = p.inv_mass[i] == 0;
  return f;
}

}  // namespace

SlumpCapture runSlumpCapture(const sim::rigs::SlumpInputs& in, const std::vector<double>& times,
                             const RunProgress& progress, long long every) {
  SlumpCapture c;
  c.scene = sim::rigs::buildSlumpScene(in.rig, in.material);
  double release_time = -1;  // the fill's last report is the release state
  size_t next = 0;
  sim::rigs::SlumpObserver observer;
  observer.every = every;
  observer.progress = [&](const sim::Simulation& s, sim::rigs::SlumpPhase phase) {
    if (phase == sim::rigs::SlumpPhase::fill) {
      // Kept at every report of the fill: the last one is the state at the release.
      release_time = s.time();
      c.release = frameOf(s, release_time);
      if (progress) progress("fill", 0.0, s.time(), s.stepCount(), in.rig.fill_time_limit);
      return;
    }
    const double tau = s.time() - release_time;
    while (next < times.size() && times[next] <= tau + 0.5 * every * s.dt()) {
      c.frames.push_back(frameOf(s, release_time));
      ++next;
    }
    if (progress)
      progress("slump", release_time, s.time(), s.stepCount(),
               release_time + in.rig.slump_time_limit);
  };
  std::unique_ptr<sim::Simulation> final_state;
  c.outcome = sim::rigs::runSlump(c.scene, in.rig, observer, &final_state);
  c.final_state = frameOf(*final_state, c.outcome.release_time);
  if (c.release.centre.empty()) c.release = c.final_state;
  while (c.frames.size() < times.size()) c.frames.push_back(c.final_state);
  return c;
}

}  // namespace graintwin::twin
