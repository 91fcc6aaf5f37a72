graintwin_add_test(test_calibrate
  SOURCES test_parameter_space.cpp test_designs.cpp test_gaussian_process.cpp
    test_acquisition.cpp test_posterior.cpp test_identifiability.cpp test_calibration_loop.cpp
  LIBS graintwin::calibrate)

# The campaign's bookkeeping (spec, store, seeds), apart from the numerical core.
graintwin_add_test(test_calibrate_campaign
  SOURCES test_campaign_store.cpp test_sensitivity.cpp test_twin_curves.cpp
  LIBS graintwin::calibrate)

# graintwin calibrate end to end (bash SCRIPT GRAINTWIN SOURCE_DIR): bad input refused before
# any run; a campaign killed with SIGKILL and resumed, and under mpirun -np 3, the same as one
# run straight through with --jobs 2; mu_r from three repeat slump recordings within 10 % in
# 30 simulations, its 95 % interval holding the truth; a sensitivity study (6 twins) that finds
# mu_r raising the pile beyond the scatter; the drum's two photos jointly, killed and resumed.
foreach(script cli_calibrate_inputs calibrate_resume_mpi calibrate_slump_mu_r calibrate_sensitivity
        calibrate_drum)
  add_test(NAME ${script}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh $<TARGET_FILE:graintwin> ${PROJECT_SOURCE_DIR})
  set_tests_properties(${script} PROPERTIES ENVIRONMENT "GOMP_SPINCOUNT=1000" LABELS calibrate)
endforeach()
