#include "body_kernels.h"

// The wide packs below never cross a call (the kernel is inlined into the function compiled for
// its instruction set): the warning that their calling convention differs without AVX is moot.
#pragma GCC diagnostic ignored "-Wpsabi"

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

// For bodies [k, k + lanes of T) whose force and torque are complete: the torque in the body frame
// (the next drift's half kick takes it), and with `kick` the final half kick of velocity and
// angular momentum, with the full-step angular velocity.
template <class T>
[[gnu::always_inline]] inline void finishBodyLanes(ClumpBodies& B, size_t k, double dt, bool kick) {
  using namespace body_lanes;
  const Rotation<T> R(load<T>(B.rotation, k));
  const V3<T> torque_body = R.rotateInverse(load<T>(B.torque, k));
  store(B.torque_body, k, torque_body);
  if (!kick) return;
  const double half = 0.5 * dt;
  const T half_t = splat<T>(half);
  const V3<T> inv_inertia = load<T>(B.inv_inertia, k);
  store(B.velocity, k,
        load<T>(B.velocity_half, k) + (half_t * load<T>(B.inv_mass, k)) * load<T>(B.force, k));
  V3<T> lb = load<T>(B.angular_momentum_half, k) + half_t * torque_body;
  resistSpin(lb, load<T>(B.spin_resistance, k), half, inv_inertia);
  store(B.angular_momentum, k, lb);
  store(B.omega, k, R.rotate(scaledBy(lb, inv_inertia)));
  // The members keep the predicted velocities of the drift: the next drift overwrites them
  // before any contact reads them, and snapshot() derives their full-step values from the body.
}

// What a run of bodies goes through: the drift, or the finish (with the kick or without).
struct Drift {
  double dt;
  [[gnu::always_inline]] void operator()(auto lanes, ClumpBodies& B, size_t k) const {
    driftBodyLanes<decltype(lanes)>(B, k, dt);
  }
};
struct Finish {
  double dt;
  bool kick;
  [[gnu::always_inline]] void operator()(auto lanes, ClumpBodies& B, size_t k) const {
    finishBodyLanes<decltype(lanes)>(B, k, dt, kick);
  }
};

// Bodies [k, last) in groups of T's lanes, the rest in the build's own pack and one at a time
// (all of them round alike in this file, so where the groups fall does not matter).
template <class T, class Kernel>
[[gnu::always_inline]] inline void run(const Kernel& kernel, ClumpBodies& B, size_t k,
                                       size_t last) {
  using body_lanes::Pack;
  constexpr size_t lanes = body_lanes::laneCount(T{});
  constexpr size_t pack = body_lanes::laneCount(Pack{});
  for (; k + lanes <= last; k += lanes) kernel(T{}, B, k);
  for (; k + pack <= last; k += pack) kernel(Pack{}, B, k);
  for (; k < last; ++k) kernel(0.0, B, k);
}

#if defined(__AVX512F__)
// A native build for AVX-512F: its widest pack at compile time.
using Pack8 = double __attribute__((vector_size(8 * sizeof(double))));
#elif !defined(__AVX__)
// A baseline build's wider packs, each in a function compiled for its instruction set.
#define GRAINTWIN_BODY_LANES_AT_RUN_TIME 1
using Pack4 = double __attribute__((vector_size(4 * sizeof(double))));
using Pack8 = double __attribute__((vector_size(8 * sizeof(double))));

template <class Kernel>
[[gnu::target("avx2")]] void runAvx2(const Kernel& kernel, ClumpBodies& B, size_t k, size_t last) {
  run<Pack4>(kernel, B, k, last);
}
template <class Kernel>
[[gnu::target("avx512f")]] void runAvx512(const Kernel& kernel, ClumpBodies& B, size_t k,
                                          size_t last) {
  run<Pack8>(kernel, B, k, last);
}
#endif

// A run of bodies through `kernel` in lanes of `width`.
template <class Kernel>
void runAtWidth(const Kernel& kernel, ClumpBodies& B, std::int32_t first, std::int32_t last,
                int width) {
  const auto k = static_cast<size_t>(first), end = static_cast<size_t>(last);
  switch (width) {
    case 1:
      run<double>(kernel, B, k, end);
      return;
#if defined(__AVX512F__)
    case 8:
      run<Pack8>(kernel, B, k, end);
      return;
#elif defined(GRAINTWIN_BODY_LANES_AT_RUN_TIME)
    case 4:
      runAvx2(kernel, B, k, end);
      return;
    case 8:
      runAvx512(kernel, B, k, end);
      return;
#endif
    default:
      run<body_lanes::Pack>(kernel, B, k, end);
  }
}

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
  runAtWidth(Drift{dt}, B, first, last, width);
}

void finishBodies(ClumpBodies& B, std::int32_t first, std::int32_t last, double dt, bool kick,
                  int width) {
  runAtWidth(Finish{dt, kick}, B, first, last, width);
}

}  // namespace graintwin::sim
