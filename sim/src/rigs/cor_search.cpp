#include "graintwin/sim/rigs/cor_search.h"

#include <sstream>

namespace graintwin::sim::rigs {

namespace {

InputLocation targetKey(const DropRigDef& rig) {
  return {rig.source, 0, 0, "search.target_restitution"};
}

}  // namespace

CorSearchResult searchInputRestitution(const DropRigDef& rig, const MaterialSet& m, double target) {
  CorSearchResult out;
  out.target = target > 0 ? target : rig.target_restitution;
  if (out.target <= 0)
    GT_INPUT_ERROR(targetKey(rig), "no target: give [search] target_restitution or --target");
  const auto f = [&](double e) {
    out.evaluations.push_back(runDrops(rig, m, e));
    return out.evaluations.back().restitution - out.target;
  };
  const RootResult root = bracketRoot(f, rig.search_low, rig.search_high, rig.search_tolerance,
                                      1e-4, rig.search_max_evaluations);
  if (!root.bracketed) {
    std::ostringstream s;
    s << "the target " << out.target << " is outside what the bracket produces: input "
      << rig.search_low << " gives " << out.evaluations[0].restitution << ", input "
      << rig.search_high << " gives " << out.evaluations[1].restitution
      << " (widen search.low / search.high)";
    GT_INPUT_ERROR(targetKey(rig), s.str());
  }
  out.input_restitution = root.x;
  out.measured = root.fx + out.target;
  out.converged = root.converged;
  for (const DropSeries& d : out.evaluations)
    if (d.input_restitution == root.x) {
      out.measured_std = d.restitution_std;
      out.warnings = d.warnings;
    }
  if (!out.converged)
    out.warnings.push_back("not converged within search.max_evaluations: the best input is given");
  return out;
}

}  // namespace graintwin::sim::rigs
