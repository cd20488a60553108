# No kernel bond across a crack one particle wide (rock visibility): two intact blocks of one body separated by a row
# of broken particles, straight or at 45 degrees, at h/dp 1.0, 1.3 and 1.5; block A slides along the crack and block B
# must stay exactly at rest with -rift_rock_visibility (the default).  Without it bonds reach over the row and B moves
# (the test can fail), except for the straight row at h/dp 1.0: there the support 2h ends exactly at the 2 dp across it.
add_executable(test_rock_visibility test_rock_visibility.cxx)
target_link_libraries(test_rock_visibility PRIVATE rift)
function(rift_visibility_test name np)
  string(JOIN " " args ${ARGN})
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DEXE=$<TARGET_FILE:test_rock_visibility>" -DNP=${np} -DMPIEXEC=${MPIEXEC_EXECUTABLE}
    "-DARGS=${args}" -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${name}.log -P ${PROJECT_SOURCE_DIR}/cmake/RunTutorial.cmake)
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${RIFT_TEST_ENV}" LABELS unit PROCESSORS ${np})
endfunction()
foreach(crack straight diagonal)
  foreach(hdp 1.0 1.3 1.5)
    string(REPLACE "." "" tag ${hdp})
    rift_visibility_test(rock_visibility_${crack}_h${tag} 1 -crack ${crack} -rift_h_over_dp ${hdp} -expect hidden)
    if(crack STREQUAL "straight" AND hdp STREQUAL "1.0")
      rift_visibility_test(rock_visibility_${crack}_h${tag}_off 1 -crack ${crack} -rift_h_over_dp ${hdp} -rift_rock_visibility 0 -expect hidden)
    else()
      rift_visibility_test(rock_visibility_${crack}_h${tag}_off 1 -crack ${crack} -rift_h_over_dp ${hdp} -rift_rock_visibility 0 -expect bonded)
    endif()
  endforeach()
endforeach()
# a hidden bond stays broken: the straight row's debris slides out along the crack, the faces (2 dp apart, inside the
# support at h/dp 1.3) stay unbonded; with -rift_rock_visibility_keep 0 they bond again once it has gone (B moves)
rift_visibility_test(rock_visibility_vanish_h13 1 -crack vanish -rift_h_over_dp 1.3 -steps 300 -expect hidden)
rift_visibility_test(rock_visibility_vanish_h13_nokeep 1 -crack vanish -rift_h_over_dp 1.3 -steps 300 -rift_rock_visibility_keep 0 -expect bonded)
rift_visibility_test(rock_visibility_vanish_h13_np2 2 -crack vanish -rift_h_over_dp 1.3 -steps 300 -expect hidden)
# the owners of a pair on different ranks find the same broken particles between them
rift_visibility_test(rock_visibility_diagonal_h13_np3 3 -crack diagonal -rift_h_over_dp 1.3 -expect hidden)
# one body with scattered holes (broken particles) deforming: both owners of a pair hide it or neither, so the pair
# forces stay equal and opposite and the momentum is conserved to round-off (a one-sided rule fails by 3e-5 to 9e-2)
foreach(hdp 1.0 1.3 1.5)
  string(REPLACE "." "" tag ${hdp})
  rift_visibility_test(rock_visibility_holes_h${tag} 1 -crack holes -n 16 -rift_h_over_dp ${hdp} -expect conserved -tol 1e-12)
endforeach()
rift_visibility_test(rock_visibility_holes_h13_np2 2 -crack holes -n 16 -rift_h_over_dp 1.3 -expect conserved -tol 1e-12)
# a cracking sample (hydrofrac, h/dp 0.875: its diagonal bonds reach over a 45-degree row; cracks through the peak, contact
# on hidden pairs): the hidden bonds are the same on 1-3 ranks and across a restart on another rank count, bit for bit
rift_ranks_test(ranks_hydrofrac_cracking_1to3 3 -rift_scene hydrofrac -rift_dp 1.6e-3 -ts_max_time 8e-4)
rift_ranks_test(restart_hydrofrac_cracking_2_to_3_ranks 3 -test restart -rift_scene hydrofrac -rift_dp 1.6e-3 -steps 2000 -restart_sizes 2,3 -checkpoint restart_hydrofrac.h5)
# -help lists the pre-stage's options (read in RiftSetUp, after the scene, in a block of their own: -help prints a
# block's title once) and the visibility options, with their real defaults
add_test(NAME help_lists_relax_and_visibility COMMAND $<TARGET_FILE:test_rock_visibility> -crack straight -steps 1 -help)
set_tests_properties(help_lists_relax_and_visibility PROPERTIES ENVIRONMENT "${RIFT_TEST_ENV}" LABELS unit
  PASS_REGULAR_EXPRESSION "-rift_relax_time <0\\. : 0\\.>.*-rift_relax_monitor <now 0 : formerly 0>.*-rift_rock_visibility_keep: <TRUE : TRUE>")
