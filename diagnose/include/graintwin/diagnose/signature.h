// Step 3 of a diagnosis (docs/diagnose.md): where the twin and the recordings disagree. Each
// normalised residual belongs to a physical quantity (a flank angle, the pile height, the flow
// rate...) at a place on the pile or the force-time curve (the flanks, the cap, the column
// standing or not, the bulk density, the curve's rise, plateau and tail, the arrival, the
// drained angle, the pile below a hopper). The signature is the list of those the twin misses
// by more than `threshold` sigma, each with its sign, in plain words; the effect library
// (effect_library.h) matches effects against the signs.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "graintwin/diagnose/residuals.h"

namespace graintwin::diagnose {

enum class Quantity {
  flank_angle,      // deg, a pile's flank (slump, or the pile below a hopper)
  pile_height,      // the cap
  bulk_density,     // of the fill
  column_failed,    // 0/1: the column fell
  flow_rate,        // the force-time curve's plateau slope
  discharge_time,   // its rise (5-95 % of the mass)
  discharged_mass,  // its tail (the final reading)
  arrival_time,     // the first grains on the platform
  drained_angle,    // the crater left in the hopper
};

constexpr int kQuantityCount = 9;

// The quantity of a metrics.json key ("pile_below." keys: the pile's quantities); none for
// keys that are not one of them.
std::optional<Quantity> quantityOf(const std::string& observable);
// "flank angle", "pile height (the cap)", ...
const char* quantityName(Quantity q);
// "slump" or "hopper": the rig that measures `q` (pile quantities: both; the first named).
const char* quantityRig(Quantity q);

struct SignatureItem {
  Residual residual;
  Quantity quantity = Quantity::flank_angle;
  int sign = 0;      // +1 the simulation is above the recording, -1 below, 0 within threshold
  std::string text;  // "slump-a: the left flank angle is 4.1 deg low (3.2 sigma)"
};

struct Signature {
  std::vector<SignatureItem> items;  // every residual with a quantity, in the residuals' order
  double threshold = 2;              // |z| above which an item counts (sigma)
  std::string text;                  // the significant items in plain words, or "nowhere"
};

Signature residualSignature(const std::vector<Residual>& residuals, double threshold = 2);

}  // namespace graintwin::diagnose
