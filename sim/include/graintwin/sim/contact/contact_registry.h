// THE registry of contact-model combinations: the only compositions the pair loop is
// instantiated for. An unknown name is a config error that lists these.
#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <utility>

#include "graintwin/sim/contact/contact_evaluator.h"

namespace graintwin::sim {

enum class RollingModelKind { none, edem, cdt, epsd };

inline constexpr std::array<std::pair<std::string_view, RollingModelKind>, 4> kRollingModels{{
    {"edem", RollingModelKind::edem},  // default, the seed's model
    {"cdt", RollingModelKind::cdt},
    {"epsd", RollingModelKind::epsd},
    {"none", RollingModelKind::none},
}};

inline std::optional<RollingModelKind> rollingModelFromName(std::string_view name) {
  for (const auto& [n, k] : kRollingModels)
    if (n == name) return k;
  return std::nullopt;
}

inline std::string_view rollingModelName(RollingModelKind kind) {
  for (const auto& [n, k] : kRollingModels)
    if (k == kind) return n;
  return "?";
}

// Calls f.template operator()<Evaluator>() with the evaluator type for `kind`.
template <class F>
decltype(auto) withContactModel(RollingModelKind kind, F&& f) {
  switch (kind) {
    case RollingModelKind::edem: return f.template operator()<ContactEvaluator<RollingEdem>>();
    case RollingModelKind::cdt: return f.template operator()<ContactEvaluator<RollingCdt>>();
    case RollingModelKind::epsd: return f.template operator()<ContactEvaluator<RollingEpsd>>();
    case RollingModelKind::none: break;
  }
  return f.template operator()<ContactEvaluator<RollingNone>>();
}

}  // namespace graintwin::sim
