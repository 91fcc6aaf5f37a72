// metrics.json (docs/compare.md): schema "graintwin.metrics" version 1; per metric its key,
// value and uncertainty in the display unit the key names, the compared values, tolerance and
// verdict; the alignment estimates; provenance of both sides. Written atomically.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "graintwin/compare/comparison.h"

namespace graintwin::compare {

inline constexpr const char* kMetricsSchema = "graintwin.metrics";
inline constexpr int kMetricsSchemaVersion = 2;  // 2: replicates, repeated parameters

nlohmann::json metricJson(const Metric& metric);
nlohmann::json forceAlignmentJson(const ForceAlignment& alignment);
nlohmann::json metricsJson(const Comparison& comparison);
void writeMetricsJson(const Comparison& comparison, const std::string& path);

}  // namespace graintwin::compare
