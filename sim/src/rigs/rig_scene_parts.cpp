#include "graintwin/sim/rigs/rig_scene_parts.h"

#include <algorithm>
#include <cmath>

#include "graintwin/sim/simulation.h"

namespace graintwin::sim::rigs {

WallDef rigWall(const std::string& name, const std::string& material, WallType type, Vec3 point,
                Vec3 normal, double radius, double length, bool inside) {
  WallDef w;
  w.name = name;
  w.material = material;
  w.type = type;
  w.point = point;
  w.normal = normal;
  w.radius = radius;
  w.length = length;
  w.inside = inside;
  return w;
}

double reachRadius(const MaterialSet& m) {
  double factor = 1;
  for (const auto& s : m.shapes) {
    const ClumpShapeProperties p = computeShapeProperties(s.shape, 40);
    factor = std::max(factor, p.bounding_radius / p.equivalent_radius);
  }
  return maxRadius(m.size) * factor;
}

std::vector<PourDef> rigPours(const MaterialSet& m, PourDef base, size_t count, double rate) {
  base.material = m.particle.name;
  base.size = m.size;
  if (m.shapes.empty()) {
    base.count = count;
    base.rate = rate;
    return {base};
  }
  double total = 0;
  for (const auto& s : m.shapes) total += s.fraction;
  std::vector<PourDef> out;
  for (const auto& s : m.shapes) {
    PourDef q = base;
    q.shape = s.shape.name;
    q.count = std::max<size_t>(1, static_cast<size_t>(std::llround(count * s.fraction / total)));
    q.rate = rate * s.fraction / total;
    out.push_back(q);
  }
  return out;
}

void setRigTimeStep(SimulationDef& def, double dt, double rayleigh_fraction,
                    double collision_steps) {
  if (dt > 0) {
    def.dt = dt;
    return;
  }
  def.dt = 1e-5;  // placeholder for the advice
  const TimeStepAdvice advice = adviseTimeStep(def);
  def.dt =
      std::min(rayleigh_fraction * advice.rayleigh_time, advice.collision_time / collision_steps);
}

RunPhase rigFillPhase(std::function<void(Simulation&, bool at_rest)> finish) {
  RunPhase p;
  p.name = "fill";
  p.end_time = [](const Simulation& s) { return s.def().end_time; };
  p.done = [](Simulation& s) {
    return s.def().rest_kinetic_energy > 0 && s.stepCount() % 100 == 0 && s.atRest();
  };
  p.finish = [finish = std::move(finish)](Simulation& s) {
    finish(s, s.time() + 0.5 * s.dt() < s.def().end_time);
  };
  return p;
}

std::string fillHeightWarning(double measured, double target) {
  const double off = measured / target - 1;
  if (std::abs(off) <= 0.05) return "";
  return "fill height " + std::to_string(measured * 1e3) + " mm is " +
         std::to_string(static_cast<int>(std::lround(off * 100))) +
         " % off the target; adjust fill.packing_fraction or the material's "
         "fill_bulk_density_kg_m3";
}

}  // namespace graintwin::sim::rigs
