// Clump bodies inside the simulation: creation, the rigid-body half of velocity Verlet, and the
// reduction of member forces to body forces. The members are ordinary spheres in the contact
// law; what differs is who moves them.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

#include "body_arrays.h"
#include "body_kernels.h"
#include "body_lanes.h"
#include "graintwin/sim/rotation_matrix.h"
#include "graintwin/sim/simulation.h"
#include "permute_array.h"
#include "work_partition.h"

namespace graintwin::sim {

namespace {

Vec3 inverse(const Vec3& inertia) {
  return {1 / inertia.x, 1 / inertia.y, 1 / inertia.z};
}

bool finiteVec(const Vec3& v) {
  return std::isfinite(v.x + v.y + v.z);
}

}  // namespace

Quaternion Simulation::randomOrientation(Random& random) {
  // Uniform on the rotation group (Shoemake 1992).
  const double u1 = random.uniform(), u2 = random.uniform(), u3 = random.uniform();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  const double t2 = 2 * std::numbers::pi * u2, t3 = 2 * std::numbers::pi * u3;
  return Quaternion{b * std::cos(t3), a * std::sin(t2), a * std::cos(t2), b * std::sin(t3)}
      .normalized();
}

void Simulation::addClump(std::int32_t shape, double factor, std::int32_t material, const Vec3& x,
                          const Quaternion& q, const Vec3& v, const Vec3& omega,
                          std::int64_t& next_id) {
  const ClumpShapeProperties props = scaled(shape_properties_[shape], factor);
  const double density = def_.materials[material].density;
  const double mass = density * props.volume;
  const Vec3 inertia = props.principal_inertia * density;
  const auto b = static_cast<std::int32_t>(bodies_.size());
  const Vec3 wb = q.rotateInverse(omega);
  const Vec3 lb{inertia.x * wb.x, inertia.y * wb.y, inertia.z * wb.z};
  ClumpBodies& B = bodies_;
  B.position.push_back(x);
  B.velocity.push_back(v);
  B.velocity_half.push_back(v);
  B.orientation.push_back(q);
  B.angular_momentum.push_back(lb);
  B.angular_momentum_half.push_back(lb);
  B.omega.push_back(omega);
  B.force.push_back(mass * def_.gravity);  // until the next force pass
  B.torque.push_back({});
  B.torque_body.push_back({});
  B.spin_resistance.push_back(0);
  B.rotation.push_back(RotationMatrix(q));
  B.inv_inertia.push_back(inverse(inertia));
  B.mass.push_back(mass);
  B.inv_mass.push_back(1 / mass);
  B.shape.push_back(shape);
  B.id.push_back(b);
  // Each member carries an equal share of the mass in the contact law, so that a clump resting
  // on all its members (a dimer dropped flat) rebounds with the input restitution.
  const size_t n = props.member_offsets.size();
  const double share = mass / static_cast<double>(n);
  const double mean_inertia = (inertia.x + inertia.y + inertia.z) / 3.0;
  for (size_t m = 0; m < n; ++m) {
    const Vec3 arm = q.rotate(props.member_offsets[m]);
    const double r = props.member_radii[m];
    particles_.addMember(next_id++, x + arm, r, share, mean_inertia / n + share * r * r, material,
                         b, props.member_offsets[m]);
    particles_.velocity.back() = v + cross(omega, arm);
    particles_.velocity_half.back() = particles_.velocity.back();
    particles_.omega.back() = omega;
    particles_.omega_half.back() = omega;
  }
}

namespace {

// Permutes an array per body (forEachBodyArray's visitor): new body k is old body new_to_old[k].
class BodyPermutation {
 public:
  BodyPermutation(const std::vector<std::int32_t>& new_to_old, int threads)
      : new_to_old_(new_to_old), threads_(threads) {}
  template <class T>
  void vec(std::vector<T>& v) const {
    permuteArray(v, new_to_old_, threads_);
  }

 private:
  const std::vector<std::int32_t>& new_to_old_;
  int threads_;
};

}  // namespace

// Bodies in the order of their first members. A list build orders the members by cell, so the
// bodies then follow them through space: the member loops run in memory order, and a thread's
// range of particles holds the members of one range of bodies (bodyRanges()). A bed in which
// few bodies are out of order (below 1 in 20) is left as it is: the permutation copies every
// body array, and the ranges are right in any order.
void Simulation::sortBodiesByMembers() {
  ClumpBodies& B = bodies_;
  ParticleArrays& p = particles_;
  const auto nb = static_cast<std::int32_t>(B.size());
  constexpr std::int32_t kNone = std::numeric_limits<std::int32_t>::max();
  std::vector<std::int32_t> first(nb, kNone);  // a body's first member (none: last of all)
  for (std::int32_t i = static_cast<std::int32_t>(p.size()) - 1; i >= 0; --i)
    if (p.body[i] >= 0) first[p.body[i]] = i;
  std::int64_t descents = 0;
  for (std::int32_t k = 1; k < nb; ++k) descents += first[k] < first[k - 1] ? 1 : 0;
  if (descents * 20 <= nb) return;
  std::vector<std::int32_t> old_of_new(nb), new_of_old(nb);
  std::iota(old_of_new.begin(), old_of_new.end(), 0);
  std::stable_sort(old_of_new.begin(), old_of_new.end(),
                   [&](std::int32_t a, std::int32_t b) { return first[a] < first[b]; });
  for (std::int32_t k = 0; k < nb; ++k) new_of_old[old_of_new[k]] = k;
  permuteBodies(old_of_new);
  for (std::int32_t& k : p.body)
    if (k >= 0) k = new_of_old[k];
}

void Simulation::permuteBodies(const std::vector<std::int32_t>& old_of_new) {
  const BodyPermutation permutation(old_of_new, threads_);
  forEachBodyArray(permutation, bodies_);
}

void Simulation::rebuildMemberLists() {
  sortBodiesByMembers();
  ClumpBodies& B = bodies_;
  const ParticleArrays& p = particles_;
  B.member_offsets.assign(B.size() + 1, 0);
  for (size_t i = 0; i < p.size(); ++i)
    if (p.body[i] >= 0) ++B.member_offsets[p.body[i] + 1];
  for (size_t k = 0; k < B.size(); ++k) B.member_offsets[k + 1] += B.member_offsets[k];
  B.members.resize(B.member_offsets.back());
  std::vector<std::int32_t> fill(B.member_offsets.begin(), B.member_offsets.end() - 1);
  for (size_t i = 0; i < p.size(); ++i)
    if (p.body[i] >= 0) B.members[fill[p.body[i]]++] = static_cast<std::int32_t>(i);
  copyMemberRows();
}

void Simulation::copyMemberRows() {
  ClumpBodies& B = bodies_;
  const ParticleArrays& p = particles_;
  B.member_arm.resize(B.members.size());
  B.member_reference.resize(B.members.size());
  for (size_t s = 0; s < B.members.size(); ++s) {
    B.member_arm[s] = p.body_offset[B.members[s]];
    B.member_reference[s] = p.reference_position[B.members[s]];
  }
}

namespace {

// Bodies per block of the drift: whole groups of the widest lanes (body_kernels.h), so that only
// a run's last block has a tail.
constexpr std::int32_t kBodyBlock = 32;
static_assert(kBodyBlock % 8 == 0);

struct DriftLimits {
  double dt;     // s
  Vec3 lo, hi;   // m, the domain
  double vmax2;  // m^2/s^2
};

// The members of body b follow it: positions, and the predicted velocities of the contact law.
// Updates the largest squared member displacement since the last list build [m^2] and the lowest
// index of a member that left the domain or belongs to a body gone non-finite or too fast.
void moveMembers(const ClumpBodies& B, ParticleArrays& p, size_t b, const DriftLimits& lim,
                 double& max_disp2, std::int32_t& worst) {
  const Vec3 xb = B.position[b], vb = B.velocity[b], wb = B.omega[b];
  const RotationMatrix R = B.rotation[b];
  const bool sane = finiteVec(xb) && finiteVec(B.velocity_half[b]) &&
                    finiteVec(B.angular_momentum_half[b]) && norm2(B.velocity_half[b]) <= lim.vmax2;
  for (std::int32_t s = B.member_offsets[b]; s < B.member_offsets[b + 1]; ++s) {
    const std::int32_t m = B.members[s];
    const Vec3 arm = R.rotate(B.member_arm[s]);
    const Vec3 xm = xb + arm;
    storeComponents(p.position[m], xm);
    storeComponents(p.velocity[m], vb + cross(wb, arm));
    storeComponents(p.omega[m], wb);
    max_disp2 = std::max(max_disp2, norm2(xm - B.member_reference[s]));
    const bool in = xm.x >= lim.lo.x && xm.x <= lim.hi.x && xm.y >= lim.lo.y && xm.y <= lim.hi.y &&
                    xm.z >= lim.lo.z && xm.z <= lim.hi.z;
    if (!sane || !in) worst = std::min(worst, m);
  }
}

}  // namespace

const std::vector<std::int32_t>& Simulation::bodyRanges() {
  using body_lanes::kWidestLanes;
  const ClumpBodies& B = bodies_;
  const std::vector<std::int32_t>& particle_bounds = threadRanges();
  const auto nb = static_cast<std::int32_t>(B.size());
  auto first_member = [&](std::int32_t k) { return B.members[B.member_offsets[k]]; };
  // A part's bodies: those whose first member is among its particles, the bound rounded up to
  // a whole group of the widest lanes (for speed: every width rounds alike). Kept monotone, so the
  // parts cover every body once even if a loaded checkpoint left the bodies unsorted (then only the
  // locality suffers, until a build re-sorts).
  body_bounds_.assign(particle_bounds.size(), nb);
  body_bounds_[0] = 0;
  for (size_t q = 1; q + 1 < particle_bounds.size(); ++q) {
    std::int32_t lo = body_bounds_[q - 1], hi = nb;
    while (lo < hi) {  // first body at or after the part's first particle
      const std::int32_t mid = lo + (hi - lo) / 2;
      if (B.member_offsets[mid] < B.member_offsets[mid + 1] &&
          first_member(mid) < particle_bounds[q])
        lo = mid + 1;
      else
        hi = mid;
    }
    body_bounds_[q] = std::min(nb, (lo + kWidestLanes - 1) / kWidestLanes * kWidestLanes);
  }
  return body_bounds_;
}

void Simulation::driftBodyRange(const IndexRange& bodies, double& max_disp2, std::int32_t& bad) {
  ClumpBodies& B = bodies_;
  ParticleArrays& p = particles_;
  DriftLimits lim{def_.dt, {}, {}, def_.max_speed * def_.max_speed};
  blowUpBox(lim.lo, lim.hi);
  // In blocks of kBodyBlock bodies, the bodies first (in lanes, body_kernels.h: every width gives
  // the same bits, so where a block's lane groups fall does not matter) and then their members:
  // a block's body data is still in the first-level cache when the members read it.
  const int width = bodyLaneWidth();
  for (std::int32_t block = bodies.first; block < bodies.last; block += kBodyBlock) {
    const std::int32_t end = std::min(bodies.last, block + kBodyBlock);
    driftBodies(B, block, end, lim.dt, width);
    for (std::int32_t k = block; k < end; ++k)
      moveMembers(B, p, static_cast<size_t>(k), lim, max_disp2, bad);
  }
}

void Simulation::gatherBodyRange(const IndexRange& bodies) {
  ClumpBodies& B = bodies_;
  const ParticleArrays& p = particles_;
  const Vec3 g = def_.gravity;
  for (std::int32_t k = bodies.first; k < bodies.last; ++k) {
    Vec3 f = B.mass[k] * g, t;
    double spin = 0;
    for (std::int32_t s = B.member_offsets[k]; s < B.member_offsets[k + 1]; ++s) {
      const std::int32_t m = B.members[s];
      f += p.force[m];
      t += cross(p.position[m] - B.position[k], p.force[m]) + p.torque[m];
      spin += p.spin_resistance[m];
    }
    B.force.set(k, f);
    B.torque.set(k, t);
    B.spin_resistance[k] = spin;
  }
  finishBodies(B, bodies.first, bodies.last, def_.dt, kick_in_gather_, bodyLaneWidth());
}

}  // namespace graintwin::sim
