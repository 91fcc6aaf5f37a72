# graintwin::diagnose: where a calibrated model and its recordings disagree, which physical
# effect is missing, and the model with it added (docs/diagnose.md). Above calibrate: every
# campaign is a calibrate campaign, every twin a `graintwin twin`.
add_library(graintwin_diagnose
  src/chi_square.cpp
  src/residuals.cpp
  src/adequacy.cpp
  src/signature.cpp
  src/effect_library.cpp
  src/judgement.cpp
  src/diagnosis_spec.cpp
  src/twin_set.cpp
  src/diagnosis.cpp
  src/diagnosis_outputs.cpp
  src/diagnosis_report.cpp
)
add_library(graintwin::diagnose ALIAS graintwin_diagnose)
target_include_directories(graintwin_diagnose PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(graintwin_diagnose PUBLIC graintwin::calibrate graintwin::sim graintwin::core)
