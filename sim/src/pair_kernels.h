// Private to sim/: the particle-particle contacts of the pair pass in lanes. The pass first
// sorts a chunk's listed pairs into those apart and those in contact (a batch), then evaluates
// the batch here several contacts per instruction (body_lanes.h; the lane width of
// bodyLaneWidth(), chosen when the program starts), then sums each particle's forces in slot
// order. The arithmetic is ContactEvaluator::evaluate's with hertzMindlin's, operation for
// operation, compiled without fused multiply-add (sim/CMakeLists.txt): every width gives the
// bits of the scalar law (tests/sim/test_pair_kernels.cpp), so where the lane groups fall (the
// chunks, the thread count) changes the speed only.
//
// Why: on a dense bed (bench dense10k, 2 contacts per sphere) a contact's square roots and
// divisions (six of them) and its long chain of dependent operations were half the step.
#pragma once

#include <cstdint>
#include <vector>

#include "graintwin/sim/contact/contact_evaluator.h"
#include "graintwin/sim/neighbor_list.h"
#include "graintwin/sim/particles.h"

namespace graintwin::sim {

// The contact models the lane kernel covers: Hertz-Mindlin with EDEM rolling or none, and no
// cohesion or the linear one. The others (CDT, EPSD, the capillary bridge) take the scalar law.
template <class Evaluator>
inline constexpr bool kPairLanesCover =
    (std::is_same_v<typename Evaluator::RollingModel, RollingEdem> ||
     std::is_same_v<
         typename Evaluator::RollingModel,
         RollingNone>)&&(std::is_same_v<typename Evaluator::CohesionModel, CohesionNone> ||
                         std::is_same_v<typename Evaluator::CohesionModel, CohesionLinear>);

// A chunk's contacts, in the order of their slots, and the kernel's results on each contact's
// first particle.
struct PairContactBatch {
  std::vector<std::int32_t> slot;   // pair slot (NeighborList::neighbor's index)
  std::vector<std::int32_t> first;  // the slot's first particle i
  std::vector<double> force[3];     // N, on i, by component
  std::vector<double> torque[3];    // N m, on i about its centre, by component
  std::vector<double> spin;         // N m, EDEM rolling magnitude on i (EDEM only)
  size_t count = 0;                 // contacts in the batch: the first `count` entries

  size_t size() const { return count; }
  void clear() { count = 0; }
  // Room for n contacts in slot and first (which may then be written directly).
  void reserveSlots(size_t n) {
    if (slot.size() < n) {
      slot.resize(n);
      first.resize(n);
    }
  }
  void add(std::int32_t s, std::int32_t i) {
    reserveSlots(count + 1);
    slot[count] = s;
    first[count] = i;
    ++count;
  }
};

// What the kernel needs besides the batch.
struct PairKernelInput {
  const ParticleArrays* particles;
  NeighborList* lists;                          // shear read and written, reactions written
  const InteractionCoefficients* coefficients;  // materials x materials
  std::int32_t materials;                       // number of materials
  double dt;                                    // s
  bool edem_rolling;                            // else no rolling resistance
  bool linear_cohesion;                         // else no cohesion
};

// Evaluates every contact of `batch` (resizing its results), in lanes of `width` (one of
// availableBodyLaneWidths()): the new shear history and the reactions on the second particles
// into the lists, the force, torque and spin resistance on the first into the batch.
void evaluatePairContacts(PairContactBatch& batch, const PairKernelInput& in, int width);

}  // namespace graintwin::sim
