# Tests: each asserts numbers against a reference, an analytic solution or a conservation law,
# or checks that bad input stops with a clear PETSc error.
set(RIFT_TEST_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# ---- reference documentation (cmake/RiftDocs.cmake): every public function and type has a doc block, and the
#      checker itself fails on a fixture that lacks them (--selftest: exactly the expected reports; and the plain
#      run on the fixture must fail)
if(Python3_Interpreter_FOUND)
  add_test(NAME docs_check_blocks COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_docblocks.py --root ${PROJECT_SOURCE_DIR} --types)
  add_test(NAME docs_check_blocks_selftest COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_docblocks.py --selftest)
  set_tests_properties(docs_check_blocks_selftest PROPERTIES PASS_REGULAR_EXPRESSION "check_docblocks selftest: PASS")
  add_test(NAME docs_check_blocks_fixture_fails COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_docblocks.py
    --include ${CMAKE_CURRENT_SOURCE_DIR}/docblocks_fixture/include --src ${CMAKE_CURRENT_SOURCE_DIR}/docblocks_fixture/src)
  set_tests_properties(docs_check_blocks_fixture_fails PROPERTIES WILL_FAIL TRUE)
  set_tests_properties(docs_check_blocks docs_check_blocks_selftest docs_check_blocks_fixture_fails PROPERTIES LABELS docs)
  # the Markdown pages' math and heading ids, rewritten for Doxygen (share/rift/doxygen_md_filter.py): its rules on a sample
  add_test(NAME docs_markdown_filter COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/share/rift/doxygen_md_filter.py --selftest)
  set_tests_properties(docs_markdown_filter PROPERTIES LABELS docs PASS_REGULAR_EXPRESSION "doxygen_md_filter selftest: PASS")
endif()
# where doxygen is installed (share/rift/deps.sh --docs): the reference documentation builds without a warning
if(DOXYGEN_EXECUTABLE)
  add_test(NAME docs_doxygen_no_warnings COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target docs)
  set_tests_properties(docs_doxygen_no_warnings PROPERTIES LABELS docs PASS_REGULAR_EXPRESSION "Doxygen: 0 warning\\(s\\)")
endif()

# ---- unit tests
add_executable(test_modules test_modules.cxx)
target_link_libraries(test_modules PRIVATE rift)
add_test(NAME modules_only_what_the_scene_needs COMMAND test_modules)

add_executable(test_kernels test_kernels.cxx)
target_link_libraries(test_kernels PRIVATE rift)
add_test(NAME kernels_normalised COMMAND test_kernels)
set_tests_properties(kernels_normalised PROPERTIES PASS_REGULAR_EXPRESSION "kernel test: PASS" FAIL_REGULAR_EXPRESSION "FAIL|ERROR")

add_executable(test_settings test_settings.cxx)
target_link_libraries(test_settings PRIVATE rift)
add_test(NAME modules_settings_and_order COMMAND test_settings)
set_tests_properties(modules_settings_and_order PROPERTIES PASS_REGULAR_EXPRESSION "settings test: PASS" FAIL_REGULAR_EXPRESSION "FAIL|ERROR")

add_executable(test_prefix test_prefix.cxx)
target_link_libraries(test_prefix PRIVATE rift)
add_test(NAME options_prefix_two_rifts COMMAND test_prefix)
add_test(NAME options_prefix_two_rifts_np2 COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -n 2 $<TARGET_FILE:test_prefix>)
set_tests_properties(options_prefix_two_rifts options_prefix_two_rifts_np2 PROPERTIES PASS_REGULAR_EXPRESSION "prefix test: PASS" FAIL_REGULAR_EXPRESSION "FAIL|ERROR")

add_executable(test_io_series test_io_series.cxx ${PROJECT_SOURCE_DIR}/src/io/series.cxx)
target_include_directories(test_io_series PRIVATE ${PROJECT_SOURCE_DIR}/include ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(test_io_series PRIVATE PkgConfig::PETSC MPI::MPI_CXX ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES})
add_test(NAME io_series_1rank COMMAND test_io_series)
add_test(NAME io_series_3ranks COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -n 3 $<TARGET_FILE:test_io_series>)

# ---- many ranks, one answer (every run compares end states particle by particle, by global id)
add_executable(test_ranks test_ranks.cxx)
target_link_libraries(test_ranks PRIVATE rift)
# rift_ranks_test(NAME NP ARGS...): test_ranks on NP oversubscribed ranks; PASS/FAIL per comparison
function(rift_ranks_test name np)
  string(JOIN " " args ${ARGN})
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DEXE=$<TARGET_FILE:test_ranks>" -DNP=${np} -DMPIEXEC=${MPIEXEC_EXECUTABLE}
    "-DARGS=${args}" -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${name}.log -P ${PROJECT_SOURCE_DIR}/cmake/RunTutorial.cmake)
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${RIFT_TEST_ENV}" LABELS mpi PROCESSORS 2)
endfunction()
# bitwise: the summation order is fixed by (cell, global id), independent of the ranks
rift_ranks_test(ranks_tank_1to4 4 -rift_scene tank -rift_tank_nh 10 -ts_max_time 0.5)
rift_ranks_test(ranks_dambreak_1to4 4 -rift_scene dambreak -rift_dambreak_nx 20 -ts_max_time 0.7 -max_imbalance 1.3)
rift_ranks_test(ranks_channel_periodic_1to3 3 -rift_scene channel -rift_channel_nh 10 -ts_max_time 0.5)
rift_ranks_test(ranks_dambreak_dmda_partition 3 -rift_scene dambreak -rift_dambreak_nx 10 -ts_max_time 0.8 -rift_partition dmda)
rift_ranks_test(ranks_tank_rk_1to2 2 -rift_scene tank -rift_tank_nh 10 -ts_max_time 0.3 -ts_type rk -sizes 1,2)
rift_ranks_test(ranks_dambreak_8 8 -rift_scene dambreak -rift_dambreak_nx 10 -ts_max_time 0.5 -sizes 1,8)
# checkpoint + restart equals the uninterrupted run, on the same and on other rank counts
rift_ranks_test(restart_same_ranks_2 2 -test restart -rift_scene dambreak -rift_dambreak_nx 20 -steps 300 -restart_sizes 2,2 -checkpoint restart_same.h5)
rift_ranks_test(restart_1_to_3_ranks 3 -test restart -rift_scene dambreak -rift_dambreak_nx 20 -steps 300 -restart_sizes 1,3 -checkpoint restart_1to3.h5)
# open faces (docs/boundaries.md): the splash out of a short open tank; the same particles leave, and the books
# (removed ids, counts, masses) survive a restart on another rank count
rift_ranks_test(ranks_dambreak_splash_open_faces 3 -rift_scene dambreak -rift_dambreak_length 1.5 -rift_dambreak_tank_height 1 -rift_dambreak_nx 10 -ts_max_time 3 -sizes 1,2,3)
rift_ranks_test(restart_splash_1_to_2_ranks 2 -test restart -rift_scene dambreak -rift_dambreak_length 1.5 -rift_dambreak_tank_height 1 -rift_dambreak_nx 10 -steps 2500 -restart_sizes 1,2 -checkpoint restart_splash.h5)
rift_ranks_test(restart_3_to_2_ranks_periodic 3 -test restart -rift_scene channel -rift_channel_nh 10 -steps 200 -restart_sizes 3,2 -checkpoint restart_3to2.h5)
# the hand-written AVX2 pair loops against the portable ones: the same sums in another order, so equal to
# round-off over a short run (chaotic flows and cracks amplify round-off later); the runs must differ somewhere
if(RIFT_HAVE_AVX2_LOOPS)
  rift_ranks_test(loops_water_avx2_vs_scalar 1 -test variant -variant rift_water_scalar_loop -sizes 1 -rift_scene dambreak -rift_dambreak_nx 20 -ts_max_time 0.3 -tol 1e-9)
  rift_ranks_test(loops_rock_avx2_vs_scalar 1 -test variant -variant rift_rock_scalar_loop -sizes 1 -rift_scene compression -ts_max_steps 50 -tol 1e-9)
  rift_ranks_test(loops_rock_avx2_vs_generic 1 -test variant -variant rift_rock_generic_simd -sizes 1 -rift_scene compression -ts_max_steps 50 -tol 1e-9)
  # the artificial stress in every loop: the compression scene has none (no principal tension), the cantilever has;
  # Monaghan's and the central form (-rift_rock_artificial_stress_central, docs/rock.md)
  rift_ranks_test(loops_rock_avx2_vs_scalar_artificial_stress 1 -test variant -variant rift_rock_scalar_loop -sizes 1 -rift_scene plate -rift_rock_artificial_stress 0.3 -ts_max_steps 200 -tol 1e-9)
  rift_ranks_test(loops_rock_avx2_vs_scalar_central_stress 1 -test variant -variant rift_rock_scalar_loop -sizes 1 -rift_scene plate -rift_rock_artificial_stress 0.3 -rift_rock_artificial_stress_central -ts_max_steps 200 -tol 1e-9)
  rift_ranks_test(loops_rock_avx2_vs_generic_central_stress 1 -test variant -variant rift_rock_generic_simd -sizes 1 -rift_scene plate -rift_rock_artificial_stress 0.3 -rift_rock_artificial_stress_central -ts_max_steps 200 -tol 1e-9)
  rift_ranks_test(loops_rock_avx2_vs_generic_artificial_stress 1 -test variant -variant rift_rock_generic_simd -sizes 1 -rift_scene plate -rift_rock_artificial_stress 0.3 -ts_max_steps 200 -tol 1e-9)
  # the trial density rate -rho tr L (-rift_rock_continuity corrected, docs/bending.md) in every loop
  rift_ranks_test(loops_rock_avx2_vs_scalar_corrected_continuity 1 -test variant -variant rift_rock_scalar_loop -sizes 1 -rift_scene plate -rift_rock_continuity corrected -ts_max_steps 200 -tol 1e-9)
  rift_ranks_test(loops_rock_avx2_vs_generic_corrected_continuity 1 -test variant -variant rift_rock_generic_simd -sizes 1 -rift_scene plate -rift_rock_continuity corrected -ts_max_steps 200 -tol 1e-9)
  rift_ranks_test(loops_rock_avx2_vs_scalar_mirror_clamp 1 -test variant -variant rift_rock_scalar_loop -sizes 1 -rift_scene plate -rift_rock_clamp_mirror -ts_max_steps 200 -tol 1e-9)
endif()
# the mixed-precision trial (float pair arithmetic, any instruction set): float round-off, 3e-7 of the stress
rift_ranks_test(loops_rock_mixed_vs_double 1 -test variant -variant rift_rock_mixed_precision -sizes 1 -rift_scene compression -ts_max_steps 50 -tol 1e-2)
rift_ranks_test(loops_rock_mixed_vs_double_corrected_continuity 1 -test variant -variant rift_rock_mixed_precision -sizes 1 -rift_scene plate -rift_rock_continuity corrected -ts_max_steps 200 -tol 1e-2)
rift_ranks_test(loops_rock_mixed_vs_double_central_stress 1 -test variant -variant rift_rock_mixed_precision -sizes 1 -rift_scene plate -rift_rock_artificial_stress 0.3 -rift_rock_artificial_stress_central -ts_max_steps 200 -tol 1e-2)
# the relaxed state of the pre-stage, written on 1 rank and read on 2 instead of relaxing: the same run, bit for bit
rift_ranks_test(relax_file_1_to_2_ranks 2 -test relaxfile -sizes 1,2 -checkpoint relax_file_1_to_2.h5 -rift_scene tunnel -rift_dp 0.5 -rift_relax_time 3 -ts_max_time 0.02)
add_test(NAME restart_bad_files COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.sh $<TARGET_FILE:ex1_tank> ${CMAKE_CURRENT_BINARY_DIR}/restart_bad_files)
set_tests_properties(restart_bad_files PROPERTIES ENVIRONMENT "${RIFT_TEST_ENV}" PASS_REGULAR_EXPRESSION "restart checks: PASS" FAIL_REGULAR_EXPRESSION "FAIL")
# a particle lost in a migration stops the run with its id
add_test(NAME migration_lost_particle_np2 COMMAND ${CMAKE_COMMAND} "-DCMD=${MPIEXEC_EXECUTABLE} --oversubscribe -n 2 $<TARGET_FILE:ex1_tank> -rift_tank_nh 10 -ts_max_steps 5 -rift_test_lose_particle 7" "-DREGEX=Particle 7 was lost in the migration at step 0" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_error.cmake)
set_tests_properties(migration_lost_particle_np2 PROPERTIES ENVIRONMENT "${RIFT_TEST_ENV}")

# ---- stability: hard cases stay stable
add_test(NAME stability_tank_20s COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ex1_tank> -DNP=1
  "-DARGS=-rift_tank_nh 20 -ts_max_time 20 -tank_vtol 0.01 -tank_drift 0.1 -tank_decay 0.01"
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/stability_tank_20s.log -P ${PROJECT_SOURCE_DIR}/cmake/RunTutorial.cmake)
add_test(NAME stability_dambreak_impact COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ex2_dambreak> -DNP=1
  "-DARGS=-rift_dambreak_nx 80 -ts_max_time 1.3 -dambreak_prefix stability"
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/stability_dambreak_impact.log -P ${PROJECT_SOURCE_DIR}/cmake/RunTutorial.cmake)

# ---- bad input: a clear PETSc error whose message the test checks
function(rift_error_test name regex exe)
  string(JOIN " " args ${ARGN})
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:${exe}> ${args}" "-DREGEX=${regex}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_error.cmake)
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${RIFT_TEST_ENV}" LABELS badinput)
endfunction()
rift_error_test(bad_scene "Unknown Rift scene 'nosuch'" ex2_dambreak -rift_scene nosuch)
rift_error_test(bad_kernel "Unknown Rift kernel 'nosuch'" ex2_dambreak -rift_kernel nosuch)
rift_error_test(bad_density "-rift_water_rho0 -1. must be positive" ex2_dambreak -rift_water_rho0 -1)
rift_error_test(bad_spacing "-rift_dp 0. must be positive" ex2_dambreak -rift_dp 0)
rift_error_test(bad_h "-rift_h_over_dp -2. must be positive" ex2_dambreak -rift_h_over_dp -2)
rift_error_test(bad_cfl "-rift_cfl 2. must lie in" ex2_dambreak -rift_cfl 2)
rift_error_test(bad_option_value "Input string" ex2_dambreak -rift_dambreak_nx abc)
rift_error_test(bad_geometry_outside "lies outside the domain" ex3_embed -blob_lift 2)
# open faces (docs/boundaries.md): over the top of a closed side is an error that names the face and says it is no leak;
# an open face on a periodic direction, an unknown face and a z face in 2D are refused
rift_error_test(open_faces_closed_side "through its closed face xmax .x = [0-9.]+., past the end of the walls that line it .over their top, not a wall leak.: declare the face open to remove what leaves there .-rift_open_faces xmax,ymax." ex2_dambreak -rift_dambreak_length 1.5 -rift_dambreak_tank_height 1 -rift_dambreak_nx 10 -ts_max_time 3 -rift_open_faces ymax)
rift_error_test(open_faces_periodic "Face xmax is declared open, but direction x is periodic" ex2_dambreak -rift_scene channel -rift_open_faces xmax)
rift_error_test(open_faces_unknown "-rift_open_faces: unknown face 'top'; give a comma-separated list of xmin, xmax, ymin, ymax, zmin, zmax, or none" ex2_dambreak -rift_open_faces ymax,top)
rift_error_test(open_faces_adapt_basic "-ts_adapt_type basic cannot follow a change of the local particle count in PETSc 3.18 .its work vectors keep the old size., which a migration between ranks or a removal through an open face makes" ex2_dambreak -rift_dambreak_nx 10 -ts_adapt_type basic)
# a wall that leaks is an error even where the faces beyond it are open: the tank (open sides and top) with water far too
# compressible for its depth (c0 = 2 m/s, 10 sqrt(g H) = 30 m/s) is pressed into the corner of its walls
rift_error_test(wall_leak_tank "Particle [0-9]+ .water. at .* is inside the wall layers on the [xy]m[ai][nx] side of a wall box .[xy] between .*: the wall leaks" ex1_tank -rift_tank_nh 10 -rift_water_c0 2 -ts_max_time 2)
rift_error_test(open_faces_z_in_2d "-rift_open_faces: face 'zmin' does not exist in a 2D scene" ex2_dambreak -rift_open_faces zmin)
rift_error_test(bad_geometry_inconsistent "exceeds the tank length" ex2_dambreak -rift_dambreak_width 8 -rift_dambreak_length 5)
rift_error_test(fixed_dt_too_large "exceeds the stable limit" ex2_dambreak -rift_dambreak_nx 10 -ts_adapt_type none -ts_dt 0.01)
rift_error_test(periodic_too_short "Periodic length .* is below twice the support" ex4_channel -rift_channel_length 0.05)
rift_error_test(bad_partition "Unknown option nosuch for -rift_partition" ex1_tank -rift_partition nosuch)
rift_error_test(bad_relax_damping "Relaxation damping 0. must be finite and positive" ex13_tunnel -rift_dp 0.5 -rift_relax_time 1 -rift_relax_damping 0)
rift_error_test(relax_not_converged "The relaxation pre-stage did not bring the largest speed below 0.001 m/s .solids. and 0.01 m/s .water. within 0.01 s" ex13_tunnel -rift_dp 0.5 -rift_relax_time 0.01)
rift_error_test(bad_skin "-rift_skin -0.5 must be non-negative" ex2_dambreak -rift_dambreak_nx 10 -rift_skin -0.5)
rift_error_test(bad_skin_phase "-rift_skin_water -1. must be non-negative" ex2_dambreak -rift_dambreak_nx 10 -rift_skin_water -1)
rift_error_test(bad_relax_speed_water "-rift_relax_speed_water 0. must be positive" ex13_tunnel -rift_dp 0.5 -rift_relax_time 1 -rift_relax_speed_water 0)
rift_error_test(particle_leaves_domain "left the domain" ex2_dambreak -rift_dambreak_nx 10 -rift_dambreak_far_wall false -ts_max_time 5)
set_tests_properties(io_series_3ranks stability_tank_20s stability_dambreak_impact modules_only_what_the_scene_needs PROPERTIES ENVIRONMENT "${RIFT_TEST_ENV}")

# ---- install test (packaging; see tests/install/CMakeLists.txt)
add_subdirectory(install)
# ---- benchmark (make bench; not a test)
add_subdirectory(bench)
# ---- other TS types drive the same right-hand side (free fall: rk and ssp exact for constant
#      acceleration; forward Euler is first order, its centroid error is dt/t = 1/54 here)
foreach(tstype rk ssp)
  add_test(NAME ts_type_${tstype} COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ex3_embed> -DNP=1
    "-DARGS=-ts_type ${tstype} -ts_max_time 0.05" -DOUT=${CMAKE_CURRENT_BINARY_DIR}/ts_type_${tstype}.log -P ${PROJECT_SOURCE_DIR}/cmake/RunTutorial.cmake)
endforeach()
add_test(NAME ts_type_euler COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ex3_embed> -DNP=1
  "-DARGS=-ts_type euler -ts_max_time 0.05 -blob_tol 0.02" -DOUT=${CMAKE_CURRENT_BINARY_DIR}/ts_type_euler.log -P ${PROJECT_SOURCE_DIR}/cmake/RunTutorial.cmake)

# rock tests: each group declares its tests in a fragment beside this file
file(GLOB RIFT_TEST_FRAGMENTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
list(FILTER RIFT_TEST_FRAGMENTS EXCLUDE REGEX "check_error.cmake$")
foreach(frag IN LISTS RIFT_TEST_FRAGMENTS)
  include(${frag})
endforeach()
# the linearised rock operator in thin plates (docs/bending.md): the linear correction is soft in bending, weights
# exact for quadratic fields are not, the Timoshenko and plane-strain continuum references, and the clamp's share
# (root rotation with fixed clamp particles, none with a mirror clamp)
add_test(NAME bending_operator_check COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/share/rift/bending_operator.py check)
# the plate under water deflects as the plate under a body load of the same resultant, and with artificial stress the
# t/dp 10 plate is linear in its load (docs/bending.md, "The water-loaded plate")
add_test(NAME plate_water_acts_as_weight COMMAND bash ${PROJECT_SOURCE_DIR}/tests/check_plate_load.sh $<TARGET_FILE:ex9_waterplate>)
set_tests_properties(plate_water_acts_as_weight PROPERTIES PASS_REGULAR_EXPRESSION "plate load: PASS")
# the mirror clamp does what the linearised operator says (ex9's dry plate at t/dp 5: Rift and the operator within
# 0.5 %, with the mirror and the fixed clamp; docs/bending.md, "The mirror clamp"), on 1, 2, 3 and 6 ranks and across a
# restart the same bits (its partners' velocities are gathered on every rank; the scalar loop: with the loop tests)
add_test(NAME plate_mirror_clamp_vs_operator COMMAND bash ${PROJECT_SOURCE_DIR}/tests/check_mirror_clamp.sh $<TARGET_FILE:ex9_waterplate> ${PROJECT_SOURCE_DIR}/share/rift)
set_tests_properties(plate_mirror_clamp_vs_operator PROPERTIES ENVIRONMENT "${RIFT_TEST_ENV}" PASS_REGULAR_EXPRESSION "mirror clamp: PASS")
rift_ranks_test(ranks_waterplate_mirror_clamp_1to6 6 -rift_scene waterplate -rift_waterplate_nt 5 -rift_rock_clamp_mirror -ts_max_time 0.05 -sizes 1,2,3,6)
rift_ranks_test(ranks_dry_plate_mirror_clamp_1to6 6 -rift_scene waterplate -rift_waterplate_nt 5 -rift_waterplate_depth 0 -rift_rock_clamp_mirror -ts_max_time 0.1 -sizes 1,2,3,6)
rift_ranks_test(restart_waterplate_mirror_clamp_1_to_2 2 -test restart -rift_scene waterplate -rift_waterplate_nt 5 -rift_rock_clamp_mirror -steps 400 -restart_sizes 1,2 -checkpoint restart_mirror_clamp.h5)
add_test(NAME plate_stability_without_viscosity COMMAND bash ${PROJECT_SOURCE_DIR}/tests/check_plate_stability.sh $<TARGET_FILE:ex9_waterplate> ${PROJECT_SOURCE_DIR}/share/rift)
set_tests_properties(plate_stability_without_viscosity PROPERTIES ENVIRONMENT "${RIFT_TEST_ENV}" PASS_REGULAR_EXPRESSION "plate stability: PASS")
# the tables of the tutorials' reference outputs in docs/validation.md are what share/rift/validation_tables.py makes of
# tutorials/output/*.out (run it after changing an output)
add_test(NAME validation_tables_up_to_date COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/share/rift/validation_tables.py --check)
# the hydrofrac scene's jittered lattice and pressurised start (pre-stage hook, pump) on 1 and 2 ranks: the same bits
rift_ranks_test(ranks_hydrofrac_jitter_prestage_1to2 2 -rift_scene hydrofrac -rift_dp 3.2e-3 -rift_hydrofrac_jitter 0.01 -rift_hydrofrac_seed 3 -ts_max_time 1e-4 -sizes 1,2)

# -rift_monitor_progress: the last line reports the end of the run on standard error; a bad interval is a clear error
add_test(NAME monitor_progress_tank COMMAND $<TARGET_FILE:ex1_tank> -rift_tank_nh 10 -ts_max_time 0.1 -rift_monitor_progress 0.001)
set_tests_properties(monitor_progress_tank PROPERTIES PASS_REGULAR_EXPRESSION "progress: t 0.1 of 0.1 s \\(100.0 %\\), step [0-9]+, dt [0-9.e+-]+ s, [0-9.e+-]+ particle-steps/s, [0-9]+ s elapsed, done")
add_test(NAME monitor_progress_bad COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ex1_tank> -rift_tank_nh 10 -ts_max_time 0.1 -rift_monitor_progress fast" "-DREGEX=-rift_monitor_progress fast: give the seconds of wall time between lines" -P ${PROJECT_SOURCE_DIR}/tests/check_error.cmake)

# A mistyped resolution is refused before anything is allocated, with the particle count and the memory it needs
add_test(NAME bad_resolution_tank COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ex1_tank> -rift_tank_nh 100000" "-DREGEX=Scene 'tank': its domain holds up to [0-9.e+]+ particles at dp = [0-9.e+-]+ .about [0-9.e+]+ GB at about 1 kB per particle., far more than the [0-9.]+ GB of memory available" -P ${PROJECT_SOURCE_DIR}/tests/check_error.cmake)
add_test(NAME bad_resolution_dambreak COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ex2_dambreak> -rift_dambreak_nx 30000" "-DREGEX=Scene 'dambreak': its domain holds up to [0-9.e+]+ particles" -P ${PROJECT_SOURCE_DIR}/tests/check_error.cmake)
add_test(NAME bad_resolution_tunnel COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ex13_tunnel> -rift_dp 1e-7" "-DREGEX=Scene 'tunnel': its domain holds up to [0-9.e+]+ particles at dp = 1e-07" -P ${PROJECT_SOURCE_DIR}/tests/check_error.cmake)

# The Table 3 study driver skips complete cases and reruns changed ones (issue 16 item 7)
add_test(NAME study_resume COMMAND bash ${PROJECT_SOURCE_DIR}/tests/check_study_resume.sh /usr/bin/python3 ${PROJECT_SOURCE_DIR}/share/rift/tunnel_study.py ${CMAKE_CURRENT_BINARY_DIR}/study_resume)
set_tests_properties(study_resume PROPERTIES PASS_REGULAR_EXPRESSION "study resume: PASS")
# the strength bisection of the stability brackets (docs/strength.md) on a stand-in solver
add_test(NAME brackets_bisect COMMAND bash ${PROJECT_SOURCE_DIR}/tests/check_brackets_bisect.sh /usr/bin/python3 ${PROJECT_SOURCE_DIR}/share/rift/tunnel_brackets.py ${CMAKE_CURRENT_BINARY_DIR}/brackets_bisect)
set_tests_properties(brackets_bisect PROPERTIES PASS_REGULAR_EXPRESSION "brackets bisect: PASS")
add_test(NAME hydrofrac_study_resume COMMAND bash ${PROJECT_SOURCE_DIR}/tests/check_hydrofrac_resume.sh /usr/bin/python3 ${PROJECT_SOURCE_DIR}/share/rift/hydrofrac_study.py ${CMAKE_CURRENT_BINARY_DIR}/hydrofrac_resume)
set_tests_properties(hydrofrac_study_resume PROPERTIES PASS_REGULAR_EXPRESSION "hydrofrac resume: PASS")
# the UCS ensembles (docs/flaws.md) resume from their per-run records, on a stand-in solver
add_test(NAME hydrofrac_ensemble_resume COMMAND bash ${PROJECT_SOURCE_DIR}/tests/check_ensemble_resume.sh /usr/bin/python3 ${PROJECT_SOURCE_DIR}/share/rift/hydrofrac_ensemble.py ${CMAKE_CURRENT_BINARY_DIR}/ensemble_resume)
set_tests_properties(hydrofrac_ensemble_resume PROPERTIES PASS_REGULAR_EXPRESSION "ensemble resume: PASS")

# "What resolution do I need?" on the stored accuracy-cost table (share/rift/resolution.py; issue 16 item 6)
set(_res /usr/bin/python3 ${PROJECT_SOURCE_DIR}/share/rift/resolution.py)
add_test(NAME resolution_plate_5pct COMMAND ${_res} --case plate --error 5%)
set_tests_properties(resolution_plate_5pct PROPERTIES PASS_REGULAR_EXPRESSION "H/dp = 14 \\(tabulated; expected error 0.0498; observed order 1.45")
add_test(NAME resolution_plate_3pct COMMAND ${_res} --case plate --error 3%)
set_tests_properties(resolution_plate_3pct PROPERTIES PASS_REGULAR_EXPRESSION "H/dp = 20 \\(fitted, extrapolated beyond H/dp 14; expected error 0.0297")
add_test(NAME resolution_dambreak_cannot COMMAND ${_res} --case dambreak --error 5%)
set_tests_properties(resolution_dambreak_cannot PROPERTIES PASS_REGULAR_EXPRESSION "cannot answer: the error of case dambreak does not fall with resolution")
add_test(NAME resolution_plate_too_far COMMAND ${_res} --case plate --error 0.1%)
set_tests_properties(resolution_plate_too_far PROPERTIES PASS_REGULAR_EXPRESSION "cannot answer: case plate would need H/dp = [0-9]+ .*too far to extrapolate")
add_test(NAME resolution_unknown_case COMMAND ${_res} --case tunnel --error 5%)
set_tests_properties(resolution_unknown_case PROPERTIES PASS_REGULAR_EXPRESSION "cannot answer: no case 'tunnel'")

# The karst tunnel's pictures (issue 16 item 4): zoomed snapshots, the crack map by mode and time, the animation
add_test(NAME tunnel_plots_zoom_crackmap_animation COMMAND bash ${PROJECT_SOURCE_DIR}/tests/check_tunnel_plots.sh $<TARGET_FILE:ex13_tunnel> /usr/bin/python3 ${PROJECT_SOURCE_DIR}/share/rift/tunnel_plots.py ${CMAKE_CURRENT_BINARY_DIR}/tunnel_plots)
set_tests_properties(tunnel_plots_zoom_crackmap_animation PROPERTIES PASS_REGULAR_EXPRESSION "tunnel plots: PASS" ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# ---- output fields by name (issue 16 item 4, docs/design.md): speed = |v|, the rock's failure index, the named scalars
add_test(NAME output_fields_rock COMMAND ${CMAKE_COMMAND} -E env sh -c "rm -rf out_fields_rock && $<TARGET_FILE:ex6_disc> -rift_disc_nd 20 -ts_max_time 0.001 -rift_output_dir out_fields_rock > out_fields_rock.log && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_output_fields.py out_fields_rock disc --rock")
add_test(NAME output_fields_water COMMAND ${CMAKE_COMMAND} -E env sh -c "rm -rf out_fields_water && $<TARGET_FILE:ex1_tank> -rift_tank_nh 10 -ts_max_time 0.05 -rift_output_dir out_fields_water > out_fields_water.log && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_output_fields.py out_fields_water tank --water")
set_tests_properties(output_fields_rock output_fields_water PROPERTIES PASS_REGULAR_EXPRESSION "output fields: PASS" FAIL_REGULAR_EXPRESSION "FAIL" WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
