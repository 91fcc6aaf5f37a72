# Cohesion: linear (EDEM V1) and capillary bridges.
graintwin_add_test(test_sim_cohesion
  SOURCES test_cohesion.cpp
  LIBS graintwin::sim)

# Clumped-sphere particles.
graintwin_add_test(test_sim_clumps
  SOURCES test_clumps.cpp
  LIBS graintwin::sim)

# Outputs (result.h5, VTK, CSV, summary.json), config errors and the sim command line.
graintwin_add_test(test_sim_output
  SOURCES test_output.cpp test_config_errors.cpp test_cli.cpp test_cli_resume.cpp
          test_cli_output_lock.cpp
  LIBS graintwin::sim ${HDF5_C_LIBRARIES}
  SERIAL)
target_include_directories(test_sim_output PRIVATE ${HDF5_C_INCLUDE_DIRS})
if(TARGET graintwin)
  add_dependencies(test_sim_output graintwin)
  target_compile_definitions(test_sim_output PRIVATE GRAINTWIN_BINARY="$<TARGET_FILE:graintwin>")
else()
  set_source_files_properties(test_cli.cpp test_cli_resume.cpp test_cli_output_lock.cpp
    PROPERTIES HEADER_FILE_ONLY ON)
endif()

# Verification tests against analytic values (contact kernels, Hertz impact, restitution,
# oblique impact, rolling, moving walls, energy, determinism) and unit tests of walls, size
# distributions and time-step guidance.
graintwin_add_test(test_sim
  SOURCES test_contact_kernels.cpp test_hertz_impact.cpp test_restitution.cpp test_oblique_impact.cpp
          test_rolling.cpp test_moving_walls.cpp test_energy.cpp test_determinism.cpp
          test_size_distribution.cpp test_walls.cpp test_timestep.cpp test_work_partition.cpp
          test_body_kernels.cpp test_normal_force_limit.cpp
          test_pair_kernels.cpp
  LIBS graintwin::sim)
# The threads' particle ranges and the clump kernels are private to sim/ (sim/src/).
target_include_directories(test_sim PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)
target_link_libraries(test_sim PRIVATE OpenMP::OpenMP_CXX)
# The scalar law it compares the lanes with, rounded as sim/src/pair_kernels.cpp rounds.
set_source_files_properties(test_pair_kernels.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")

# Pouring and loose bulk density.
graintwin_add_test(test_sim_pouring
  SOURCES test_pouring.cpp
  LIBS graintwin::sim)

# Checkpoint and restart.
graintwin_add_test(test_sim_checkpoint
  SOURCES test_checkpoint.cpp test_run_driver.cpp
  LIBS graintwin::sim)

# Triangle meshes: STL, welding, candidate grid, sphere-mesh contact features.
graintwin_add_test(test_sim_mesh
  SOURCES test_mesh.cpp
  LIBS graintwin::sim)

# Mesh walls in the engine, with capillary bridges.
graintwin_add_test(test_sim_mesh_walls
  SOURCES test_mesh_walls.cpp test_mesh_bridges.cpp
  LIBS graintwin::sim)

# Rigs and their measurements (docs/rigs.md): pile profiles of known geometry, rig and
# material descriptions with located errors, a small slump.
graintwin_add_test(test_sim_rigs
  SOURCES test_rigs_profile.cpp test_rigs_config.cpp test_rigs_slump.cpp test_rigs_cli.cpp
          test_rigs_plausibility.cpp
  LIBS graintwin::sim)
if(TARGET graintwin)
  add_dependencies(test_sim_rigs graintwin)
  target_compile_definitions(test_sim_rigs PRIVATE GRAINTWIN_BINARY="$<TARGET_FILE:graintwin>")
else()
  set_source_files_properties(test_rigs_cli.cpp PROPERTIES HEADER_FILE_ONLY ON)
endif()

# The drop test and CoR search, the inclined plane and the rotating drum (docs/rigs.md).
graintwin_add_test(test_sim_rigs_small
  SOURCES test_rigs_drop.cpp test_rigs_incline.cpp test_rigs_drum.cpp test_rigs_small_config.cpp
  LIBS graintwin::sim)

# The flat-bottomed hopper (docs/rigs.md): mass accounting, platform weight, arrival time, the
# bundled description and its located errors, the command line end to end.
graintwin_add_test(test_sim_rigs_hopper
  SOURCES test_rigs_hopper.cpp test_rigs_hopper_cli.cpp
  LIBS graintwin::sim)
if(TARGET graintwin)
  add_dependencies(test_sim_rigs_hopper graintwin)
  target_compile_definitions(test_sim_rigs_hopper PRIVATE GRAINTWIN_BINARY="$<TARGET_FILE:graintwin>")
else()
  set_source_files_properties(test_rigs_hopper_cli.cpp PROPERTIES HEADER_FILE_ONLY ON)
endif()

# Inputs that used to hang, crash, run with wrong physics or leave half-written outputs
# (size windows without probability, pours without interactions, tiny snapshot intervals,
# particles outside the domain, huge fills, duplicate interactions, unresolvable clumps, bad
# --set keys), refused with the key; the CLI's exit codes and outputs for them.
graintwin_add_test(test_sim_guards
  SOURCES test_input_guards.cpp test_cli_guards.cpp
  LIBS graintwin::sim ${HDF5_C_LIBRARIES}
  SERIAL)
target_include_directories(test_sim_guards PRIVATE ${HDF5_C_INCLUDE_DIRS})
if(TARGET graintwin)
  add_dependencies(test_sim_guards graintwin)
  target_compile_definitions(test_sim_guards PRIVATE GRAINTWIN_BINARY="$<TARGET_FILE:graintwin>")
else()
  set_source_files_properties(test_cli_guards.cpp PROPERTIES HEADER_FILE_ONLY ON)
endif()

# Rig runs checkpointed and resumed (slump killed in its fill and slump phases, hopper in its
# discharge), SIGTERM on a rig run, --resume without a checkpoint.
if(TARGET graintwin)
  graintwin_add_test(test_sim_rigs_resume
    SOURCES test_rigs_resume.cpp
    LIBS graintwin::sim ${HDF5_C_LIBRARIES})
  target_include_directories(test_sim_rigs_resume PRIVATE ${HDF5_C_INCLUDE_DIRS})
  add_dependencies(test_sim_rigs_resume graintwin)
  target_compile_definitions(test_sim_rigs_resume PRIVATE GRAINTWIN_BINARY="$<TARGET_FILE:graintwin>")
endif()

# Scene features: walls removed at a given time, particles deleted as they leave, pack
# insertion.
graintwin_add_test(test_sim_scene
  SOURCES test_wall_removal.cpp test_particle_deletion.cpp test_pack_insertion.cpp
  LIBS graintwin::sim)
