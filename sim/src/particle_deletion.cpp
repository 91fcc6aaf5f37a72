// Deleting the particles that left the domain or entered a sink (particle_deletion.h).
#include <algorithm>
#include <limits>
#include <numeric>

#include "domain_box.h"
#include "graintwin/sim/simulation.h"

namespace graintwin::sim {

namespace {

// The cause that takes a particle or clump centred at `x` (one of its members at `member`):
// 0 the domain, 1 + k sink k, or -1 none. A frozen particle is never taken.
int causeOf(const SimulationDef& def, const Vec3& x, const Vec3& member) {
  if (def.leaving_domain == LeavingDomain::remove &&
      !inside(member, def.domain_min, def.domain_max))
    return 0;
  for (size_t k = 0; k < def.sinks.size(); ++k)
    if (inside(x, def.sinks[k].region_min, def.sinks[k].region_max)) return 1 + static_cast<int>(k);
  return -1;
}

}  // namespace

void Simulation::blowUpBox(Vec3& lo, Vec3& hi) const {
  if (def_.leaving_domain == LeavingDomain::remove) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    lo = {-inf, -inf, -inf};
    hi = {inf, inf, inf};
  } else {
    lo = def_.domain_min;
    hi = def_.domain_max;
  }
}

DeletionCount Simulation::deletedTotal() const {
  DeletionCount total;
  for (const DeletionCount& d : deletions_) {
    total.particles += d.particles;
    total.clumps += d.clumps;
    total.mass += d.mass;
  }
  return total;
}

void Simulation::markLeaving() {
  const ParticleArrays& p = particles_;
  const ClumpBodies& B = bodies_;
  const size_t n = p.size();
  doomed_.assign(n, 0);
  // A clump's cause, from its first member that decides one (members in body order).
  std::vector<int> body_cause(B.size(), -1);
  for (size_t b = 0; b < B.size(); ++b)
    for (std::int32_t s = B.member_offsets[b]; s < B.member_offsets[b + 1] && body_cause[b] < 0;
         ++s)
      body_cause[b] = causeOf(def_, B.position[b], p.position[B.members[s]]);
  for (size_t b = 0; b < B.size(); ++b) {
    if (body_cause[b] < 0) continue;
    DeletionCount& count = deletions_[body_cause[b]];
    ++count.clumps;
    count.mass += B.mass[b];
    for (std::int32_t s = B.member_offsets[b]; s < B.member_offsets[b + 1]; ++s) {
      doomed_[B.members[s]] = 1;
      ++count.particles;
    }
  }
  for (size_t i = 0; i < n; ++i) {
    if (p.body[i] >= 0 || p.inv_mass[i] == 0) continue;
    const int cause = causeOf(def_, p.position[i], p.position[i]);
    if (cause < 0) continue;
    doomed_[i] = 1;
    ++deletions_[cause].particles;
    deletions_[cause].mass += p.mass[i];
  }
}

bool Simulation::deleteLeaving() {
  if (def_.leaving_domain != LeavingDomain::remove && def_.sinks.empty()) return false;
  const ParticleArrays& p = particles_;
  const auto n = static_cast<std::int32_t>(p.size());
  // A quick look first (on the threads): most steps delete nothing.
  bool any = false;
#pragma omp parallel for num_threads(threads_) reduction(|| : any) if (n >= kMinParallelParticles)
  for (std::int32_t i = 0; i < n; ++i) {
    const bool free_sphere = p.body[i] < 0 && p.inv_mass[i] > 0;
    const bool member = p.body[i] >= 0;
    any = any || ((free_sphere || member) && causeOf(def_, p.position[i], p.position[i]) >= 0) ||
          (member && causeOf(def_, bodies_.position[p.body[i]], p.position[i]) >= 0);
  }
  if (!any) return false;
  markLeaving();
  // Clump bodies first: the survivors keep their order, the particles their new body indices.
  ClumpBodies& B = bodies_;
  if (B.size() > 0) {
    std::vector<std::int32_t> old_of_new, new_of_old(B.size(), -1);
    for (size_t b = 0; b < B.size(); ++b) {
      const std::int32_t first = B.members[B.member_offsets[b]];
      if (doomed_[first]) continue;
      new_of_old[b] = static_cast<std::int32_t>(old_of_new.size());
      old_of_new.push_back(static_cast<std::int32_t>(b));
    }
    if (old_of_new.size() < B.size()) {
      permuteBodies(old_of_new);
      for (std::int32_t i = 0; i < n; ++i)
        if (particles_.body[i] >= 0 && !doomed_[i])
          particles_.body[i] = new_of_old[particles_.body[i]];
    }
  }
  rebuildLists(&doomed_);
  rebuildMemberLists();
  max_displacement_ = 0;
  wall_displacement_ = 0;
  return true;
}

}  // namespace graintwin::sim
