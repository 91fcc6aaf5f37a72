# graintwin::compare: one experiment's observables against one simulation's: alignment,
# metrics with tolerances, metrics.json and the self-contained HTML report (docs/compare.md).
# Depends on core only.
add_library(graintwin_compare
  src/html_text.cpp
  src/resample.cpp
  src/svg_plot.cpp
  src/observables.cpp
  src/profile_alignment.cpp
  src/image_pairing.cpp
  src/tolerances.cpp
  src/force_signal.cpp
  src/platform_anchors.cpp
  src/cross_correlation.cpp
  src/force_alignment.cpp
  src/metrics.cpp
  src/drum_metrics.cpp
  src/replicate_spread.cpp
  src/replicate_band.cpp
  src/replicate_comparison.cpp
  src/family_verdict.cpp
  src/observables_io.cpp
  src/comparison.cpp
  src/metrics_json.cpp
  src/report_sections.cpp
  src/report_plots.cpp
  src/report_html.cpp
)
add_library(graintwin::compare ALIAS graintwin_compare)
target_include_directories(graintwin_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(graintwin_compare PUBLIC graintwin::core nlohmann_json::nlohmann_json)
