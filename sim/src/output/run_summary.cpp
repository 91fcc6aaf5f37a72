#include "graintwin/sim/output/run_summary.h"

#include <algorithm>

#include "graintwin/core/atomic_file.h"
#include "graintwin/sim/output/def_json.h"
#include "graintwin/sim/simulation.h"

namespace graintwin::sim {

namespace {

using nlohmann::json;

json adviceJson(const TimeStepAdvice& a) {
  return {{"rayleigh_time_s", a.rayleigh_time},
          {"collision_time_s", a.collision_time},
          {"suggested_dt_s", a.suggested_dt},
          {"unsafe", a.unsafe},
          {"warnings", a.warnings}};
}

json wallsJson(const std::vector<WallFinal>& walls) {
  json j = json::object();
  for (const auto& w : walls)
    j[w.name] = {
        {"force_N", toJson(w.force)}, {"torque_Nm", toJson(w.torque)}, {"removed", w.removed}};
  return j;
}

json countJson(const DeletionCount& c) {
  return {{"particles", c.particles}, {"clumps", c.clumps}, {"mass_kg", c.mass}};
}

// The totals, and per cause.
json deletedJson(const std::vector<DeletedFinal>& deleted) {
  DeletionCount total;
  json by = json::object();
  for (const auto& d : deleted) {
    total.particles += d.count.particles;
    total.clumps += d.count.clumps;
    total.mass += d.count.mass;
    by[d.cause] = countJson(d.count);
  }
  json j = countJson(total);
  j["by_cause"] = by;
  return j;
}

json poursJson(const std::vector<PourFinal>& pours) {
  json j = json::array();
  for (const auto& p : pours) {
    const PourShortfall why = p.outcome.shortfall;
    j.push_back(
        {{"index", p.index},
         {"material", p.material},
         {"requested", p.outcome.requested},
         {"placed", p.outcome.placed},
         {"complete", p.outcome.complete()},
         {"shortfall", why == PourShortfall::none ? json(nullptr) : json(pourShortfallName(why))}});
  }
  return j;
}

}  // namespace

const char* runStopName(RunStop stop) {
  switch (stop) {
    case RunStop::end_time:
      return "end_time";
    case RunStop::rest:
      return "rest";
    case RunStop::interrupted:
      return "interrupted";
    case RunStop::error:
      return "error";
  }
  return "?";
}

RunSummary summarize(const Simulation& sim, double wall_time_s, RunStop stop, size_t snapshots) {
  RunSummary s;
  s.particles = sim.particles().size();
  s.steps = sim.stepCount();
  s.simulated_time = sim.time();
  s.end_time = sim.def().end_time;
  s.dt = sim.dt();
  s.wall_time = wall_time_s;
  s.threads = sim.threads();
  s.kinetic_energy = sim.kineticEnergy();
  s.contacts = sim.contactCount();
  s.neighbor_list_builds = sim.neighbors().builds;
  s.snapshots = snapshots;
  s.advice = sim.timeStepAdvice();
  s.stop = stop;
  s.state_hash = sim.stateHash().hex();
  const size_t plain_walls = sim.walls().size();
  for (size_t k = 0; k < sim.wallForces().size(); ++k) {
    const WallForceHistory& h = sim.wallForces()[k];
    WallFinal w{h.name, {}, {}, false};
    if (!h.force.empty()) w.force = h.force.back();
    if (!h.torque.empty()) w.torque = h.torque.back();
    w.removed = k < plain_walls ? sim.walls()[k].removed : sim.meshes()[k - plain_walls].removed;
    s.walls.push_back(w);
  }
  for (size_t k = 0; k < sim.deletions().size(); ++k)
    s.deleted.push_back({k == 0 ? "domain" : sim.def().sinks[k - 1].name, sim.deletions()[k]});
  for (size_t k = 0; k < sim.def().pours.size(); ++k) {
    const PourDef& pour = sim.def().pours[k];
    s.pours.push_back({k, pour.material, pourOutcome(pour, sim.pourStates()[k]), pour.attempts});
  }
  return s;
}

std::vector<std::string> pourShortfalls(const RunSummary& summary) {
  std::vector<std::string> lines;
  for (const auto& p : summary.pours) {
    if (p.outcome.complete()) continue;
    std::string line = "pour[" + std::to_string(p.index) + "]: placed " +
                       std::to_string(p.outcome.placed) + " of " +
                       std::to_string(p.outcome.requested) + " particles: ";
    if (p.outcome.shortfall == PourShortfall::no_room)
      line += "no room in the insertion region after " + std::to_string(p.attempts) +
              " attempts per particle (enlarge the region, lower rate_per_s or raise attempts)";
    else
      line += "the run ended before the pour finished (raise end_time_s or rate_per_s)";
    lines.push_back(line);
  }
  return lines;
}

json toJson(const RunSummary& s) {
  // A resumed run timed only the steps after its checkpoint.
  const std::int64_t timed_steps = s.steps - std::max<std::int64_t>(s.resumed_from_step, 0);
  const double steps_per_s = s.wall_time > 0 ? timed_steps / s.wall_time : 0.0;
  const json resumed = s.resumed_from_step >= 0 ? json(s.resumed_from_step) : json(nullptr);
  return {{"schema", kSummarySchema},
          {"schema_version", kSummarySchemaVersion},
          {"graintwin_version", GRAINTWIN_VERSION},
          {"kind", "simulation"},
          {"config_file", s.config_file},
          {"completed", s.stop == RunStop::end_time || s.stop == RunStop::rest},
          {"stop_reason", runStopName(s.stop)},
          {"message", s.message},
          {"particles", s.particles},
          {"steps", s.steps},
          {"simulated_time_s", s.simulated_time},
          {"end_time_s", s.end_time},
          {"dt_s", s.dt},
          {"wall_time_s", s.wall_time},
          {"steps_per_s", steps_per_s},
          {"particle_steps_per_s", steps_per_s * static_cast<double>(s.particles)},
          {"threads", s.threads},
          {"kinetic_energy_j", s.kinetic_energy},
          {"contacts", s.contacts},
          {"neighbor_list_builds", s.neighbor_list_builds},
          {"snapshots", s.snapshots},
          {"time_step", adviceJson(s.advice)},
          {"walls", wallsJson(s.walls)},
          {"pours", poursJson(s.pours)},
          {"deleted", deletedJson(s.deleted)},
          {"state_hash", s.state_hash},
          {"resumed_from_step", resumed}};
}

void writeSummary(const std::string& path, const RunSummary& summary) {
  writeFileAtomically(path, toJson(summary).dump(2) + "\n");
}

}  // namespace graintwin::sim
