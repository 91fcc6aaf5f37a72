# graintwin::calibrate: the numerical core of a calibration campaign (docs/calibrate.md):
# parameter spaces, space-filling designs, Gaussian-process surrogates, batched expected
# improvement, the posterior by MCMC and the identifiability verdicts. Pure and seeded: the
# same completed runs and seed give the same proposals. Depends on core only (and Eigen).
add_library(graintwin_calibrate
  src/random.cpp
  src/parameter_space.cpp
  src/sobol.cpp
  src/latin_hypercube.cpp
  src/lbfgs.cpp
  src/nelder_mead.cpp
  src/matern52.cpp
  src/gp_linear_algebra.cpp
  src/gaussian_process.cpp
  src/gp_fit.cpp
  src/expected_improvement.cpp
  src/objective.cpp
  src/scatter.cpp
  src/acquisition.cpp
  src/ensemble_sampler.cpp
  src/posterior.cpp
  src/identifiability.cpp
  src/calibrator.cpp
)
add_library(graintwin::calibrate ALIAS graintwin_calibrate)
target_include_directories(graintwin_calibrate PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(graintwin_calibrate PUBLIC graintwin::core Eigen3::Eigen)
