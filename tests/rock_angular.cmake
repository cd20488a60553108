# Angular momentum of a free stressed rock block (docs/rock.md, "Angular momentum"): no support, no gravity, a uniform
# initial stress that relaxes.  The continuum has no internal torque; the SPH rock's pair forces must not make one.
add_executable(test_rock_angular test_rock_angular.cxx)
target_link_libraries(test_rock_angular PRIVATE rift)
function(rift_angular_test name)
  string(JOIN " " args ${ARGN})
  set(np 1)
  if(name MATCHES "_np2$")
    set(np 2)
  endif()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DEXE=$<TARGET_FILE:test_rock_angular>" -DNP=${np} -DMPIEXEC=${MPIEXEC_EXECUTABLE}
    "-DARGS=${args}" -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${name}.log -P ${PROJECT_SOURCE_DIR}/cmake/RunTutorial.cmake)
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${RIFT_TEST_ENV}" LABELS unit)
endfunction()
# central pair forces (an isotropic stress, no correction, no artificial stress) and the kick-drift-kick step:
# the angular momentum stays zero to round-off
rift_angular_test(rock_angular_central -stress -1e6,-1e6,0 -rift_rock_correction none -rift_rock_artificial_stress 0 -steps 200 -tol 1e-12)
# an anisotropic stress with the full correction: torque-free up to the density weighting and the lagged correction
# matrix (measured 3.8e-4)
rift_angular_test(rock_angular_full -rift_rock_artificial_stress 0 -steps 200 -tol 2e-3)
# what is not torque-free, pinned at what was measured (docs/rock.md): the uncorrected stress divergence (2.4e-2) and
# Monaghan's artificial stress (1.9e-2 at 200 steps), a tensor that acts along grad W: its net torque needs a cut support
rift_angular_test(rock_angular_uncorrected_torque -rift_rock_correction none -rift_rock_artificial_stress 0 -steps 200 -expect torque -tol 1e-2)
rift_angular_test(rock_angular_artificial_stress_torque -rift_rock_artificial_stress 0.3 -steps 200 -expect torque -tol 1e-2)
# the trial central artificial stress (-rift_rock_artificial_stress_central: the pair force along the pair) leaves only
# the corrected operator's residual (measured 7.2e-4)
rift_angular_test(rock_angular_artificial_stress_central -rift_rock_artificial_stress 0.3 -rift_rock_artificial_stress_central -steps 200 -tol 2e-3)
rift_angular_test(rock_angular_artificial_stress_central_scalar -rift_rock_artificial_stress 0.3 -rift_rock_artificial_stress_central -rift_rock_scalar_loop -steps 200 -tol 2e-3)
# ... and the loose rock bridge that the 6 MPa pressurisation cuts out of the flawed sample comes to rest with it
# (docs/flaws.md); with Monaghan's artificial stress it keeps turning and the pre-stage stops with an error
add_test(NAME hydrofrac_P6_central_artificial_stress_rests COMMAND ${CMAKE_COMMAND} -E env ${RIFT_TEST_ENV}
  $<TARGET_FILE:ex10_hydrofrac> -rift_dp 1.6e-3 -rift_hydrofrac_pressure 6e6 -rift_rock_artificial_stress_central -ts_max_time 1e-6 -hf_csv none -hf_cracks_csv none)
set_tests_properties(hydrofrac_P6_central_artificial_stress_rests PROPERTIES LABELS tutorial
  PASS_REGULAR_EXPRESSION "pressurised start [^\n]*relaxed with damping[^\n]*largest rock speed at its end [0-9.e+-]+ m/s")
# the same in 3D (a 16 x 8 x 8 block, xz = yz = 0): the rock loops' 3D paths (the vectorised loop; AVX2 is 2D), which
# no scene runs.  Measured (docs/rock.md): central 8.8e-15, full 5.8e-4, none 5.2e-2, Monaghan's artificial stress
# 1.7e-3, the central one 5.9e-4
rift_angular_test(rock_angular_central_3d -dim 3 -l 8 -stress -1e6,-1e6,0 -rift_rock_correction none -rift_rock_artificial_stress 0 -steps 200 -tol 1e-12)
rift_angular_test(rock_angular_full_3d -dim 3 -l 8 -rift_rock_artificial_stress 0 -steps 200 -tol 2e-3)
rift_angular_test(rock_angular_uncorrected_torque_3d -dim 3 -l 8 -rift_rock_correction none -rift_rock_artificial_stress 0 -steps 200 -expect torque -tol 1e-2)
rift_angular_test(rock_angular_artificial_stress_torque_3d -dim 3 -l 8 -rift_rock_artificial_stress 0.3 -steps 200 -expect torque -tol 1e-3)
rift_angular_test(rock_angular_artificial_stress_central_3d -dim 3 -l 8 -rift_rock_artificial_stress 0.3 -rift_rock_artificial_stress_central -steps 200 -tol 1e-3)
rift_angular_test(rock_angular_artificial_stress_central_3d_scalar -dim 3 -l 8 -rift_rock_artificial_stress 0.3 -rift_rock_artificial_stress_central -rift_rock_scalar_loop -steps 200 -tol 1e-3)
# ... and on 2 ranks (the 3D ghosts and migration)
rift_angular_test(rock_angular_central_3d_np2 -dim 3 -l 8 -stress -1e6,-1e6,0 -rift_rock_correction none -rift_rock_artificial_stress 0 -steps 200 -tol 1e-12)
rift_angular_test(rock_angular_full_3d_np2 -dim 3 -l 8 -rift_rock_artificial_stress 0 -steps 200 -tol 2e-3)
