# graintwin::calibrate: the numerical core of a calibration campaign (docs/calibrate.md):
# parameter spaces, space-filling designs, Gaussian-process surrogates, batched expected
# improvement, the posterior by MCMC and the identifiability verdicts. Pure and seeded: the
# same completed runs and seed give the same proposals. The numerical core depends on core only
# (and Eigen); the campaign (spec, store, executors, outputs) runs the twin, above it.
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
  # The campaign: spec, store, executors, the loop over the twin, outputs.
  src/campaign_spec.cpp
  src/campaign_store.cpp
  src/task_process.cpp
  src/local_executor.cpp
  src/mpi_executor.cpp
  src/twin_observables.cpp
  src/recording_check.cpp
  src/campaign_runs.cpp
  src/campaign.cpp
  src/campaign_outputs.cpp
  src/twin_curves.cpp
  src/campaign_report.cpp
  src/sensitivity_study.cpp
  src/sensitivity_trends.cpp
  src/sensitivity_outputs.cpp
)
add_library(graintwin::calibrate ALIAS graintwin_calibrate)
target_include_directories(graintwin_calibrate PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(graintwin_calibrate PUBLIC graintwin::core Eigen3::Eigen)
# The campaign checks recordings in-process and runs the twin as child processes.
target_link_libraries(graintwin_calibrate PUBLIC graintwin::twin graintwin::compare)

# Open MPI (Debian's libopenmpi-dev) for `graintwin calibrate --mpi`; without it the option says
# so.
find_package(MPI COMPONENTS C)
if(MPI_C_FOUND)
  target_link_libraries(graintwin_calibrate PRIVATE MPI::MPI_C)
  target_compile_definitions(graintwin_calibrate PRIVATE GRAINTWIN_HAVE_MPI)
endif()
