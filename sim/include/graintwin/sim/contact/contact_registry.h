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

enum class CohesionModelKind { none, linear, capillary };

inline constexpr std::array<std::pair<std::string_view, CohesionModelKind>, 3> kCohesionModels{{
    {"none", CohesionModelKind::none},
    {"linear", CohesionModelKind::linear},        // EDEM linear cohesion V1, the seed's
    {"capillary", CohesionModelKind::capillary},  // Willett liquid bridge acting over a gap
}};

inline std::optional<CohesionModelKind> cohesionModelFromName(std::string_view name) {
  for (const auto& [n, k] : kCohesionModels)
    if (n == name) return k;
  return std::nullopt;
}

inline std::string_view cohesionModelName(CohesionModelKind kind) {
  for (const auto& [n, k] : kCohesionModels)
    if (k == kind) return n;
  return "?";
}

namespace detail {
template <class Rolling, class F>
decltype(auto) withCohesion(CohesionModelKind cohesion, F&& f) {
  switch (cohesion) {
    case CohesionModelKind::linear:
      return f.template operator()<ContactEvaluator<Rolling, CohesionLinear>>();
    case CohesionModelKind::capillary:
      return f.template operator()<ContactEvaluator<Rolling, CapillaryWillett>>();
    case CohesionModelKind::none: break;
  }
  return f.template operator()<ContactEvaluator<Rolling, CohesionNone>>();
}
}  // namespace detail

// Calls f.template operator()<Evaluator>() with the evaluator for the rolling and cohesion
// models: every combination of the two lists above, and nothing else, is instantiated.
template <class F>
decltype(auto) withContactModel(RollingModelKind rolling, CohesionModelKind cohesion, F&& f) {
  switch (rolling) {
    case RollingModelKind::edem: return detail::withCohesion<RollingEdem>(cohesion, f);
    case RollingModelKind::cdt: return detail::withCohesion<RollingCdt>(cohesion, f);
    case RollingModelKind::epsd: return detail::withCohesion<RollingEpsd>(cohesion, f);
    case RollingModelKind::none: break;
  }
  return detail::withCohesion<RollingNone>(cohesion, f);
}

}  // namespace graintwin::sim
