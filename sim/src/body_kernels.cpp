#include "body_kernels.h"

// The wide packs below never cross a call (the kernel is inlined into the function compiled for
// its instruction set): the warning that their calling convention differs without AVX is moot.
#pragma GCC diagnostic ignored "-Wpsabi"

#include <algorithm>

#include "body_lanes.h"

namespace graintwin::sim {

namespace {

// The first half kick and the drift of bodies [k, k + lanes of T), in lanes. Leaves in B.velocity
// and B.omega the predicted full-step velocities the members take for the contact law (the final
// kick replaces them with the step's own).
template <class T>
[[gnu::always_inline]] inline void driftBodyLanes(ClumpBodies& B, size_t k, double dt) {
  using namespace body_lanes;
  const double half = 0.5 * dt;
  const T half_t = splat<T>(half);
  const V3<T> a = load<T>(B.inv_mass, k) * load<T>(B.force, k);
  const V3<T> vh = load<T>(B.velocity, k) + half_t * a;
  const V3<T> x = load<T>(B.position, k) + splat<T>(dt) * vh;
  const V3<T> inv_inertia = load<T>(B.inv_inertia, k);
  const T resist = load<T>(B.spin_resistance, k);
  // The rotational half kick (with the torque the last force pass left in the body frame), the
  // free rotation, and the predicted full-step momentum, all in the body frame.
  V3<T> lb = load<T>(B.angular_momentum, k) + half_t * load<T>(B.torque_body, k);
  resistSpin(lb, resist, half, inv_inertia);
  Quat<T> q = load<T>(B.orientation, k);
  freeRotationBodyFrame(q, lb, inv_inertia, dt);
  const Rotation<T> R(q);
  store(B.angular_momentum_half, k, lb);
  lb = lb + R.rotateInverse(half_t * load<T>(B.torque, k));
  resistSpin(lb, resist, half, inv_inertia);
  store(B.position, k, x);
  store(B.velocity_half, k, vh);
  store(B.velocity, k, vh + half_t * a);
  store(B.omega, k, R.rotate(scaledBy(lb, inv_inertia)));
  store(B.orientation, k, q);
  R.store(B.rotation, k);
}

// Bodies [k, last) in groups of T's lanes, the rest in the build's own pack and one at a time
// (all of them round alike in this file, so where the groups fall does not matter).
template <class T>
[[gnu::always_inline]] inline void driftRun(ClumpBodies& B, size_t k, size_t last, double dt) {
  using body_lanes::Pack;
  constexpr size_t lanes = body_lanes::laneCount(T{});
  constexpr size_t pack = body_lanes::laneCount(Pack{});
  for (; k + lanes <= last; k += lanes) driftBodyLanes<T>(B, k, dt);
  for (; k + pack <= last; k += pack) driftBodyLanes<Pack>(B, k, dt);
  for (; k < last; ++k) driftBodyLanes<double>(B, k, dt);
}

#if defined(__AVX512F__)
// A native build for AVX-512F: its widest pack at compile time.
using Pack8 = double __attribute__((vector_size(8 * sizeof(double))));
#elif !defined(__AVX__)
// A baseline build's wider packs, each in a function compiled for its instruction set.
#define GRAINTWIN_BODY_LANES_AT_RUN_TIME 1
using Pack4 = double __attribute__((vector_size(4 * sizeof(double))));
using Pack8 = double __attribute__((vector_size(8 * sizeof(double))));

[[gnu::target("avx2")]] void driftRunAvx2(ClumpBodies& B, size_t k, size_t last, double dt) {
  driftRun<Pack4>(B, k, last, dt);
}
[[gnu::target("avx512f")]] void driftRunAvx512(ClumpBodies& B, size_t k, size_t last, double dt) {
  driftRun<Pack8>(B, k, last, dt);
}
#endif

}  // namespace

std::vector<int> availableBodyLaneWidths() {
  std::vector<int> widths{1, body_lanes::kLanes};
#if defined(__AVX512F__)
  widths.push_back(8);
#elif defined(GRAINTWIN_BODY_LANES_AT_RUN_TIME)
  if (__builtin_cpu_supports("avx2")) widths.push_back(4);
  if (__builtin_cpu_supports("avx512f")) widths.push_back(8);
#endif
  return widths;
}

int bodyLaneWidth() {
  static const int width = availableBodyLaneWidths().back();
  return width;
}

void driftBodies(ClumpBodies& B, std::int32_t first, std::int32_t last, double dt, int width) {
  const auto k = static_cast<size_t>(first), end = static_cast<size_t>(last);
  switch (width) {
    case 1:
      driftRun<double>(B, k, end, dt);
      return;
#if defined(__AVX512F__)
    case 8:
      driftRun<Pack8>(B, k, end, dt);
      return;
#elif defined(GRAINTWIN_BODY_LANES_AT_RUN_TIME)
    case 4:
      driftRunAvx2(B, k, end, dt);
      return;
    case 8:
      driftRunAvx512(B, k, end, dt);
      return;
#endif
    default:
      driftRun<body_lanes::Pack>(B, k, end, dt);
  }
}

}  // namespace graintwin::sim
