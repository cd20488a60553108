# ex9: elastic plate clamped at both ends under a still water column (coupling; deflection vs theory)
add_executable(ex9_waterplate ex9_waterplate.cxx)
target_link_libraries(ex9_waterplate PRIVATE rift)
rift_tutorial(ex9_waterplate ex9_waterplate 1 "-rift_waterplate_nt 5")
rift_tutorial(ex9_waterplate_np2 ex9_waterplate 2 "-rift_waterplate_nt 5")
# h per phase (rock 1.2 dp, water 1.5 dp; a pair uses the larger): the same checks must hold (with the paper's tunnel
# values, rock h = dp, the pressure on the plate is +3.5 %, beyond the 3 % of the check)
add_test(NAME tutorial_ex9_waterplate_phase_h
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ex9_waterplate> -DNP=1 -DMPIEXEC=${MPIEXEC_EXECUTABLE}
          "-DARGS=-rift_waterplate_nt 5 -rift_h_over_dp_rock 1.2 -rift_h_over_dp_water 1.5 -rift_view"
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/ex9_waterplate_phase_h.log -P ${PROJECT_SOURCE_DIR}/cmake/RunTutorial.cmake)
set_tests_properties(tutorial_ex9_waterplate_phase_h PROPERTIES LABELS tutorial ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
# the mirror clamp under water (docs/bending.md, "The mirror clamp"): the span between the held columns
rift_tutorial(ex9_waterplate_mirror_clamp ex9_waterplate 1 "-rift_waterplate_nt 5 -rift_rock_clamp_mirror")
