// The library of physical effects a diagnosis can add to a material (docs/diagnose.md, "The
// effect library"). Each entry is one effect: the change to the material file (keys set, TOML
// appended), its new free parameters with their ranges (the first is its strength), and the
// direction in which each observable quantity moves as the strength grows, which is the
// residual signature it can produce. An entry decides from the model whether it applies (an
// effect the model has already, or calibrates already, is no candidate). To add an effect, add
// one entry to effectLibrary() in effect_library.cpp.
#pragma once

#include <array>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "graintwin/calibrate/campaign_spec.h"
#include "graintwin/calibrate/identifiability.h"
#include "graintwin/diagnose/signature.h"
#include "graintwin/sim/rigs/material_set.h"

namespace graintwin::diagnose {

// What an entry reads of the model: its material (with the campaign's fixed keys applied) and
// which keys the model's own calibration frees or fixes.
struct ModelFacts {
  std::string path;                  // MODEL.toml
  sim::rigs::MaterialSet material;   // as the twin reads it
  std::set<std::string> free_keys;   // dotted keys calibrated (short names expanded)
  std::set<std::string> fixed_keys;  // dotted keys --set for every run
  bool isFree(const std::string& key) const { return free_keys.count(key) > 0; }
};

// The change one effect makes to one model.
struct EffectChange {
  std::vector<std::string> switches;                  // "table.key=value" set in the material file
  std::string appended_toml;                          // tables appended to the file (shapes), or ""
  std::vector<calibrate::ParameterRange> parameters;  // new free parameters, the strength first
};

struct Effect {
  std::string id;       // "linear_cohesion": folder and JSON name
  std::string name;     // "linear cohesion (EDEM V1)"
  std::string physics;  // one sentence: what it does to the grains
  // d(simulated quantity)/d(strength) per Quantity (index = the enum's value), roughly in
  // the quantity's sigma: +1 up, -1 down, 0 hardly moved, 2 twice as far. The residual
  // signature it can close.
  std::array<int, kQuantityCount> moves{};
  // The change for `model`; throws nothing. `why_not` set (and the change empty) when the effect
  // does not apply (the model has it or calibrates it already).
  std::function<EffectChange(const ModelFacts& model, std::string& why_not)> change;
};

const std::vector<Effect>& effectLibrary();
// The entry with `id`; throws graintwin::Error when there is none.
const Effect& effectById(const std::string& id);

// Reads MODEL.toml with the campaign's fixed keys, the free and fixed key sets.
ModelFacts modelFacts(const calibrate::CampaignSpec& spec);

// How well an effect's moves explain a signature: for each significant item, |z| when the
// effect moves the quantity towards the recording (the simulation is low and the effect raises
// it, or high and it lowers it), -|z| when away, 0 when it hardly moves it.
struct SignatureMatch {
  double explained = 0;     // sum |z| of the items it moves the right way, sigma
  double contradicted = 0;  // sum |z| of the items it moves the wrong way, sigma
  double score() const { return explained - contradicted; }
  bool plausible() const { return explained >= 1 && score() > 0; }  // 1 sigma at least
};

SignatureMatch matchSignature(const Effect& effect, const Signature& signature);

// The same after the model's own refit: the residuals left by a calibration are what the
// model's parameters cannot move, so an effect helps only with the part of its moves outside
// the span of the model's sensitivities (rows named "<recording>.<observable>", in sigma per
// unit range; calibrate::Sensitivities). The moves m (one per signature item, +-1 or 0) lose
// their projection onto that span, m' = m - S (S^T S)^+ S^T m, and the effect can remove
// -z . m' / |m'| sigma of the residual along the direction left: `explained` when positive,
// `contradicted` when negative. An effect whose moves lie in the span (|m'| < 0.1 |m|) moves
// the observables as the model's parameters do already: neither.
SignatureMatch matchSignature(const Effect& effect, const Signature& signature,
                              const calibrate::Sensitivities& model);

// A candidate: an effect that applies to the model, with its change and signature match.
struct Candidate {
  const Effect* effect = nullptr;
  EffectChange change;
  SignatureMatch match;
  std::string why_not;  // set for effects that do not apply (listed, not calibrated)
};

// Every library entry against the model and the signature: the applicable ones first, ordered
// by the match's score (the library's order between equal scores), then those that do not apply.
// `sensitivities`: the model's (the projected match), or null (the signs alone).
std::vector<Candidate> rankCandidates(const ModelFacts& model, const Signature& signature,
                                      const calibrate::Sensitivities* sensitivities = nullptr);

// What would tell effects `a` and `b` apart: the quantities they move differently, with the rig
// that measures each, preferring rigs none of `rigs_present` ("slump", "hopper") is.
std::string separatingRecording(const Effect& a, const Effect& b,
                                const std::set<std::string>& rigs_present);

}  // namespace graintwin::diagnose
