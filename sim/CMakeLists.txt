add_library(graintwin_sim
  src/particles.cpp
  src/size_distribution.cpp
  src/wall.cpp
  src/timestep.cpp
  src/neighbor_list.cpp
  src/thread_split.cpp
  src/simulation.cpp
  src/validation.cpp
  src/scene_config.cpp
  src/mesh/triangle_mesh.cpp
  src/mesh/weld.cpp
  src/mesh/stl_read.cpp
  src/mesh/stl_ascii.cpp
  src/mesh/stl_write.cpp
  src/mesh/mesh_generators.cpp
  src/mesh/mesh_grid.cpp
  src/mesh/sphere_mesh_contact.cpp
  src/clump.cpp
  src/clump_dynamics.cpp
  src/body_kernels.cpp
  src/pair_kernels.cpp
  src/contact/limited_damping.cpp
  src/pouring.cpp
  src/pack_insertion.cpp
  src/particle_deletion.cpp
  src/bulk_density.cpp
  src/checkpoint.cpp
  src/run_driver.cpp
  src/mesh_wall.cpp
  # Rigs (datasets/rigs) and their measurements: docs/rigs.md.
  src/rigs/material_set.cpp
  src/rigs/slump_rig.cpp
  src/rigs/rig_plausibility.cpp
  src/rigs/half_tube_mesh.cpp
  src/rigs/slump_scene.cpp
  src/rigs/pile_measure.cpp
  src/rigs/slump_run.cpp
  src/rigs/rig_file.cpp
  src/rigs/slump_report.cpp
  src/rigs/rig_setup.cpp
  src/rigs/single_particle.cpp
  src/rigs/drop_rig.cpp
  src/rigs/drop_test.cpp
  src/rigs/bracket_root.cpp
  src/rigs/cor_search.cpp
  src/rigs/incline_rig.cpp
  src/rigs/incline_test.cpp
  src/rigs/drum_rig.cpp
  src/rigs/drum_surface.cpp
  src/rigs/drum_run.cpp
  src/rigs/rig_scene_parts.cpp
  src/rigs/hopper_rig.cpp
  src/rigs/hopper_scene.cpp
  src/rigs/hopper_run.cpp
  src/rigs/hopper_report.cpp
  src/rigs/hopper_box_mesh.cpp
  src/rigs/rig_observables.cpp
  src/rigs/small_rig_observables.cpp
)
add_library(graintwin::sim ALIAS graintwin_sim)
# The clump drift runs at the lane width the processor allows (src/body_kernels.h); without fused
# multiply-add every width rounds alike, so the results do not depend on the choice (and with
# errno left alone the lanes' square roots stay in vector registers).
set_source_files_properties(src/body_kernels.cpp PROPERTIES COMPILE_OPTIONS
                            "-ffp-contract=off;-fno-math-errno")
# The pair contacts in lanes (src/pair_kernels.h), alike: every width computes the scalar law's
# bits.
set_source_files_properties(src/pair_kernels.cpp PROPERTIES COMPILE_OPTIONS
                            "-ffp-contract=off;-fno-math-errno")
target_include_directories(graintwin_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(graintwin_sim PUBLIC graintwin::core PRIVATE OpenMP::OpenMP_CXX Eigen3::Eigen)
# Run outputs (result.h5, VTK, CSV, summary.json): sources listed in src/output.
add_subdirectory(src/output)
