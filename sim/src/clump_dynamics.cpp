// Clump bodies inside the simulation: creation, the rigid-body half of velocity Verlet, and the
// reduction of member forces to body forces. The members are ordinary spheres in the contact
// law; what differs is who moves them.
#include <omp.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "free_rotation.h"
#include "graintwin/sim/rotation_matrix.h"
#include "graintwin/sim/simulation.h"

namespace graintwin::sim {

namespace {

constexpr std::int32_t kMinParallelBodies = 256;

// EDEM rolling resistance on a body, in its principal frame (rotations keep the lengths and
// angles it uses): reduces the angular momentum `lb` along the spin direction by up to
// dt * torque, never past zero (the same friction-like limiter as for spheres).
[[gnu::always_inline]] inline void resistSpin(Vec3& lb, double torque, double dt,
                                              const Vec3& inv_inertia) {
  if (torque <= 0) return;
  const Vec3 w{lb.x * inv_inertia.x, lb.y * inv_inertia.y, lb.z * inv_inertia.z};
  const double w2 = norm2(w), p = dot(lb, w);  // |w|^2, and |w| times the momentum along w
  if (w2 == 0 || p <= 0) return;
  const double limit = dt * torque;
  // limit >= along = p / |w| without the square root: the whole spin component goes.
  if (limit * limit * w2 >= p * p)
    lb -= (p / w2) * w;
  else
    lb -= (limit / std::sqrt(w2)) * w;
}

Vec3 inverse(const Vec3& inertia) {
  return {1 / inertia.x, 1 / inertia.y, 1 / inertia.z};
}

Vec3 scaledBy(const Vec3& a, const Vec3& b) {
  return {a.x * b.x, a.y * b.y, a.z * b.z};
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
  const Vec3 L = q.rotate({inertia.x * wb.x, inertia.y * wb.y, inertia.z * wb.z});
  ClumpBodies& B = bodies_;
  B.position.push_back(x);
  B.velocity.push_back(v);
  B.velocity_half.push_back(v);
  B.orientation.push_back(q);
  B.angular_momentum.push_back(L);
  B.angular_momentum_half.push_back(L);
  B.omega.push_back(omega);
  B.force.push_back(mass * def_.gravity);  // until the next force pass
  B.torque.push_back({});
  B.spin_resistance.push_back(0);
  B.inertia.push_back(inertia);
  B.mass.push_back(mass);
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

void Simulation::rebuildMemberLists() {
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
}

double Simulation::driftBodies(std::int32_t& bad) {
  ClumpBodies& B = bodies_;
  ParticleArrays& p = particles_;
  const auto nb = static_cast<std::int32_t>(B.size());
  const double dt = def_.dt, half = 0.5 * dt;
  const Vec3 lo = def_.domain_min, hi = def_.domain_max;
  const double vmax2 = def_.max_speed * def_.max_speed;
  double max_disp2 = 0;
  std::int32_t worst = bad;
#pragma omp parallel for num_threads(threads_) schedule(static) reduction(max          \
                                                                          : max_disp2) \
    reduction(min                                                                      \
              : worst) if (nb >= kMinParallelBodies)
  for (std::int32_t k = 0; k < nb; ++k) {
    const Vec3 a = B.force[k] / B.mass[k];
    const Vec3 vh = B.velocity[k] + half * a;
    const Vec3 x = B.position[k] + dt * vh;
    const Vec3 inertia = B.inertia[k], inv_inertia = inverse(inertia);
    const double resist = B.spin_resistance[k];
    // The rotational half kick, the free rotation and the predicted full-step momentum, all in
    // the body frame: three rotations of vectors instead of a dozen.
    const RotationMatrix R0(B.orientation[k]);
    Vec3 lb = R0.rotateInverse(B.angular_momentum[k] + half * B.torque[k]);
    resistSpin(lb, resist, half, inv_inertia);
    const Vec3 Lh = R0.rotate(lb);
    Quaternion q = B.orientation[k];
    freeRotationBodyFrame(q, lb, inertia, dt);
    const RotationMatrix R(q);
    lb += R.rotateInverse(half * B.torque[k]);
    resistSpin(lb, resist, half, inv_inertia);
    const Vec3 w_pred = R.rotate(scaledBy(lb, inv_inertia));
    const Vec3 v_pred = vh + half * a;
    B.position[k] = x;
    B.velocity_half[k] = vh;
    B.angular_momentum_half[k] = Lh;
    B.orientation[k] = q;
    B.velocity[k] = v_pred;
    B.angular_momentum[k] = R.rotate(lb);
    B.omega[k] = w_pred;
    const bool sane = finiteVec(x) && finiteVec(vh) && finiteVec(Lh) && norm2(vh) <= vmax2;
    for (std::int32_t s = B.member_offsets[k]; s < B.member_offsets[k + 1]; ++s) {
      const std::int32_t m = B.members[s];
      const Vec3 arm = R.rotate(p.body_offset[m]);
      const Vec3 xm = x + arm;
      p.position[m] = xm;
      p.velocity[m] = v_pred + cross(w_pred, arm);
      p.omega[m] = w_pred;
      max_disp2 = std::max(max_disp2, norm2(xm - p.reference_position[m]));
      const bool in = xm.x >= lo.x && xm.x <= hi.x && xm.y >= lo.y && xm.y <= hi.y &&
                      xm.z >= lo.z && xm.z <= hi.z;
      if (!sane || !in) worst = std::min(worst, m);
    }
  }
  bad = worst;
  return max_disp2;
}

// The final half kick of body k once its force and torque are complete; its members take the
// rigid-body velocities.
void Simulation::kickBody(std::int32_t k) {
  ClumpBodies& B = bodies_;
  ParticleArrays& p = particles_;
  const double half = 0.5 * def_.dt;
  const Vec3 v = B.velocity_half[k] + (half / B.mass[k]) * B.force[k];
  const RotationMatrix R(B.orientation[k]);
  Vec3 lb = R.rotateInverse(B.angular_momentum_half[k] + half * B.torque[k]);
  const Vec3 inv_inertia = inverse(B.inertia[k]);
  resistSpin(lb, B.spin_resistance[k], half, inv_inertia);
  const Vec3 w = R.rotate(scaledBy(lb, inv_inertia));
  B.velocity[k] = v;
  B.angular_momentum[k] = R.rotate(lb);
  B.omega[k] = w;
  for (std::int32_t s = B.member_offsets[k]; s < B.member_offsets[k + 1]; ++s) {
    const std::int32_t m = B.members[s];
    p.velocity[m] = v + cross(w, p.position[m] - B.position[k]);
    p.omega[m] = w;
  }
}

void Simulation::gatherBodyForces() {
  ClumpBodies& B = bodies_;
  const ParticleArrays& p = particles_;
  const auto nb = static_cast<std::int32_t>(B.size());
  const Vec3 g = def_.gravity;
#pragma omp parallel for num_threads(threads_) schedule(static) if (nb >= kMinParallelBodies)
  for (std::int32_t k = 0; k < nb; ++k) {
    Vec3 f = B.mass[k] * g, t;
    double spin = 0;
    for (std::int32_t s = B.member_offsets[k]; s < B.member_offsets[k + 1]; ++s) {
      const std::int32_t m = B.members[s];
      f += p.force[m];
      t += cross(p.position[m] - B.position[k], p.force[m]) + p.torque[m];
      spin += p.spin_resistance[m];
    }
    B.force[k] = f;
    B.torque[k] = t;
    B.spin_resistance[k] = spin;
    if (kick_in_gather_) kickBody(k);  // its forces are complete: no loop of its own
  }
}

}  // namespace graintwin::sim
