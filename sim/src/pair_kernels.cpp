#include "pair_kernels.h"

// The wide packs never cross a call (the kernel is inlined into the function compiled for its
// instruction set), as in body_kernels.cpp.
#pragma GCC diagnostic ignored "-Wpsabi"

#include <cmath>
#include <numbers>

#include "body_lanes.h"

namespace graintwin::sim {

namespace {

using namespace body_lanes;

template <class T, class Mask>
[[gnu::always_inline]] inline V3<T> select3(Mask cond, const V3<T>& a, const V3<T>& b) {
  return {select(cond, a.x, b.x), select(cond, a.y, b.y), select(cond, a.z, b.z)};
}
template <class T>
[[gnu::always_inline]] inline V3<T> cross3(const V3<T>& a, const V3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
[[gnu::always_inline]] inline V3<T> times(const V3<T>& a, T s) {  // Vec3 * double
  return {a.x * s, a.y * s, a.z * s};
}
template <class Mask>
[[gnu::always_inline]] inline bool anyLane(Mask m) {
  if constexpr (std::is_same_v<Mask, bool>) {
    return m;
  } else {
    bool any = false;
    for (int l = 0; l < static_cast<int>(sizeof(m) / sizeof(m[0])); ++l) any |= m[l] != 0;
    return any;
  }
}

// The lanes' values of f(l), l = 0 .. lanes - 1.
template <class T, class F>
[[gnu::always_inline]] inline T gather(F f) {
  T v{};
  for (int l = 0; l < laneCount(v); ++l) setLane(v, l, f(l));
  return v;
}
template <class T, class F>
[[gnu::always_inline]] inline V3<T> gather3(F f) {
  return {gather<T>([&](int l) { return f(l).x; }), gather<T>([&](int l) { return f(l).y; }),
          gather<T>([&](int l) { return f(l).z; })};
}

// Contacts k .. k + lanes of T of the batch. Each line is the scalar law's (contact_evaluator.h,
// hertz_mindlin.h) with its operands in the same order.
template <class T, bool kEdem, bool kLinear>
[[gnu::always_inline]] inline void contactLanes(PairContactBatch& b, const PairKernelInput& in,
                                                size_t k) {
  constexpr int lanes = laneCount(T{});
  const ParticleArrays& p = *in.particles;
  NeighborList& nl = *in.lists;
  std::int32_t s[lanes], i[lanes], j[lanes];
  const InteractionCoefficients* c[lanes];
  for (int l = 0; l < lanes; ++l) {
    s[l] = b.slot[k + l];
    i[l] = b.first[k + l];
    j[l] = nl.neighbor[s[l]];
    c[l] = &in.coefficients[p.material[i[l]] * in.materials + p.material[j[l]]];
  }
  const T zero = splat<T>(0), one = splat<T>(1), half = splat<T>(0.5);
  // The pair's geometry (pairPass).
  const V3<T> d = gather3<T>([&](int l) { return p.position[i[l]]; }) -
                  gather3<T>([&](int l) { return p.position[j[l]]; });
  const T ri = gather<T>([&](int l) { return p.radius[i[l]]; });
  const T rj = gather<T>([&](int l) { return p.radius[j[l]]; });
  const T rsum = ri + rj;
  const T dist = squareRoot(dot(d, d));
  const V3<T> n = times(d, one / dist);
  const T delta = rsum - dist;
  const T R_star = ri * rj / rsum;
  const T m_star = one / (gather<T>([&](int l) { return p.inv_mass[i[l]]; }) +
                          gather<T>([&](int l) { return p.inv_mass[j[l]]; }));
  const V3<T> v_rel = gather3<T>([&](int l) { return p.velocity[i[l]]; }) -
                      gather3<T>([&](int l) { return p.velocity[j[l]]; });
  const V3<T> wi = gather3<T>([&](int l) { return p.omega[i[l]]; });
  const V3<T> wj = gather3<T>([&](int l) { return p.omega[j[l]]; });
  // ContactEvaluator::evaluate.
  const T arm_i = ri - half * delta, arm_j = rj - half * delta;
  const V3<T> v_contact = v_rel - cross3(times(wi, arm_i) + times(wj, arm_j), n);
  T attraction = zero;
  if constexpr (kLinear) {
    const T energy = gather<T>([&](int l) { return c[l]->cohesion_energy_density; });
    attraction = energy * std::numbers::pi * 2.0 * (2.0 * R_star) * delta;
  }
  // hertzMindlin.
  const T E_star = gather<T>([&](int l) { return c[l]->hertz.E_star; });
  const T G_star = gather<T>([&](int l) { return c[l]->hertz.G_star; });
  const T a = squareRoot(R_star * delta);
  const T S_n = 2.0 * E_star * a;
  const T S_t = 8.0 * G_star * a;
  const T vn = dot(v_contact, n);
  const T elastic = 4.0 / 3.0 * E_star * a * delta;
  const double damping_factor = -2.0 * std::sqrt(5.0 / 6.0);
  const T beta = gather<T>([&](int l) { return c[l]->hertz.beta; });
  const T beta_t = gather<T>([&](int l) { return c[l]->hertz.beta_t; });
  const T unlimited = elastic - damping_factor * beta * squareRoot(S_n * m_star) * vn;
  const T min_normal = gather<T>([&](int l) { return c[l]->hertz.min_normal; });
  const T normal = select(unlimited < min_normal, min_normal, unlimited);  // std::max
  const V3<T> v_t = v_contact - times(n, vn);
  V3<T> shear = gather3<T>([&](int l) { return nl.shear[s[l]]; });
  const T old_len2 = dot(shear, shear);
  const V3<T> projected = shear - times(n, dot(shear, n));
  const T new_len2 = dot(projected, projected);
  const V3<T> kept = times(projected, squareRoot(old_len2 / new_len2));
  shear = select3(old_len2 > zero, select3(new_len2 > zero, kept, projected), shear);
  shear = shear + times(v_t, splat<T>(in.dt));
  const V3<T> f_spring = times(shear, -S_t);
  const V3<T> f_damp = times(v_t, -(damping_factor * beta_t * squareRoot(S_t * m_star)));
  V3<T> ft = f_spring + f_damp;
  const T ft2 = dot(ft, ft);
  const T mu_s = gather<T>([&](int l) { return c[l]->hertz.mu_s; });
  const T cap = mu_s * (absolute(normal) + attraction);
  const auto sliding = ft2 > cap * cap;
  if (anyLane(sliding)) {
    const V3<T> capped = times(ft, cap / squareRoot(ft2));
    ft = select3(sliding, capped, ft);
    shear = select3(sliding, times(capped, -1.0 / S_t), shear);
  }
  // Back in ContactEvaluator::evaluate.
  const T normal_force = normal - attraction;
  const V3<T> force_i = times(n, normal_force) + ft;
  const V3<T> n_cross_ft = cross3(n, ft);
  const V3<T> torque_i = times(n_cross_ft, -arm_i), torque_j = times(n_cross_ft, -arm_j);
  T rolling_i = zero, rolling_j = zero;
  if constexpr (kEdem) {
    const T mu_r = gather<T>([&](int l) { return c[l]->mu_r; });
    rolling_i = mu_r * absolute(normal) * arm_i;
    rolling_j = mu_r * absolute(normal) * arm_j;
  }
  for (int l = 0; l < lanes; ++l) {
    const std::int32_t sl = s[l];
    nl.shear[sl] = {lane(shear.x, l), lane(shear.y, l), lane(shear.z, l)};
    nl.reaction_force[sl] = {-lane(force_i.x, l), -lane(force_i.y, l), -lane(force_i.z, l)};
    nl.reaction_torque[sl] = {lane(torque_j.x, l), lane(torque_j.y, l), lane(torque_j.z, l)};
    if constexpr (kEdem) nl.reaction_spin_resistance[sl] = lane(rolling_j, l);
  }
  storeLanes(b.force[0].data() + k, force_i.x);
  storeLanes(b.force[1].data() + k, force_i.y);
  storeLanes(b.force[2].data() + k, force_i.z);
  storeLanes(b.torque[0].data() + k, torque_i.x);
  storeLanes(b.torque[1].data() + k, torque_i.y);
  storeLanes(b.torque[2].data() + k, torque_i.z);
  if constexpr (kEdem) storeLanes(b.spin.data() + k, rolling_i);
}

// Contacts [k, last) in groups of T's lanes, the rest in the build's own pack and one at a time
// (all of them round alike in this file, so where the groups fall does not matter).
template <class T, bool kEdem, bool kLinear>
[[gnu::always_inline]] inline void runLanes(PairContactBatch& b, const PairKernelInput& in) {
  constexpr size_t lanes = laneCount(T{});
  constexpr size_t pack = laneCount(Pack{});
  const size_t last = b.size();
  size_t k = 0;
  for (; k + lanes <= last; k += lanes) contactLanes<T, kEdem, kLinear>(b, in, k);
  for (; k + pack <= last; k += pack) contactLanes<Pack, kEdem, kLinear>(b, in, k);
  for (; k < last; ++k) contactLanes<double, kEdem, kLinear>(b, in, k);
}

template <class T>
[[gnu::always_inline]] inline void runModel(PairContactBatch& b, const PairKernelInput& in) {
  if (in.edem_rolling) {
    if (in.linear_cohesion) return runLanes<T, true, true>(b, in);
    return runLanes<T, true, false>(b, in);
  }
  if (in.linear_cohesion) return runLanes<T, false, true>(b, in);
  runLanes<T, false, false>(b, in);
}

#if defined(__AVX512F__)
using Pack8 = double __attribute__((vector_size(8 * sizeof(double))));
#elif !defined(__AVX__)
#define GRAINTWIN_PAIR_LANES_AT_RUN_TIME 1
using Pack4 = double __attribute__((vector_size(4 * sizeof(double))));
using Pack8 = double __attribute__((vector_size(8 * sizeof(double))));
[[gnu::target("avx2")]] void runAvx2(PairContactBatch& b, const PairKernelInput& in) {
  runModel<Pack4>(b, in);
}
[[gnu::target("avx512f")]] void runAvx512(PairContactBatch& b, const PairKernelInput& in) {
  runModel<Pack8>(b, in);
}
#endif

}  // namespace

void evaluatePairContacts(PairContactBatch& b, const PairKernelInput& in, int width) {
  const size_t n = b.size();
  for (auto* column :
       {&b.force[0], &b.force[1], &b.force[2], &b.torque[0], &b.torque[1], &b.torque[2], &b.spin})
    if (column->size() < n) column->resize(n);
  switch (width) {
    case 1:
      return runModel<double>(b, in);
#if defined(__AVX512F__)
    case 8:
      return runModel<Pack8>(b, in);
#elif defined(GRAINTWIN_PAIR_LANES_AT_RUN_TIME)
    case 4:
      return runAvx2(b, in);
    case 8:
      return runAvx512(b, in);
#endif
    default:
      return runModel<Pack>(b, in);
  }
}

}  // namespace graintwin::sim
