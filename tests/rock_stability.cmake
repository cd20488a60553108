# Rock stability cases (test_rock_stability -case rings|blocks|tension): each prints its figures
# and PASS/FAIL; a FAIL or a non-zero exit fails the test.
add_executable(test_rock_stability test_rock_stability.cxx)
target_link_libraries(test_rock_stability PRIVATE rift)
function(rift_stability_test name np)
  string(JOIN " " args ${ARGN})
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DEXE=$<TARGET_FILE:test_rock_stability>" -DNP=${np} -DMPIEXEC=${MPIEXEC_EXECUTABLE}
    "-DARGS=${args}" -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${name}.log -P ${PROJECT_SOURCE_DIR}/cmake/RunTutorial.cmake)
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${RIFT_TEST_ENV}" LABELS stability PROCESSORS ${np})
endfunction()
# rubber rings at dp = 1e-3 (Gray et al. use 5e-4: -rift_rings_dp 5e-4, about 4x the particles and 2x the steps);
# the smallest pair distance inside a ring reaches 0.47 dp in the impact zone, hence the 0.4 dp bound
rift_stability_test(stability_rings 1 -case rings -clump_tol 0.4)
rift_stability_test(stability_blocks 1 -case blocks)
rift_stability_test(stability_tension 1 -case tension)
# without artificial stress the same plate clumps (smallest pair distance 0.44 dp against 0.87 dp with it)
rift_stability_test(stability_tension_no_artificial_stress 1 -case tension -rift_rock_artificial_stress 0 -expect_clumping)
# objective stress rate: a prestressed block turning rigidly keeps its stress turning with it
add_executable(test_rock_jaumann test_rock_jaumann.cxx)
target_link_libraries(test_rock_jaumann PRIVATE rift)
add_test(NAME rock_jaumann_rigid_rotation COMMAND test_rock_jaumann)
set_tests_properties(rock_jaumann_rigid_rotation PROPERTIES ENVIRONMENT "${RIFT_TEST_ENV}" LABELS unit)
# the failure index (RiftRockGetFailureIndex) against its closed form for three stress states, on 1 and 2 ranks
add_executable(test_rock_failure_index test_rock_failure_index.cxx)
target_link_libraries(test_rock_failure_index PRIVATE rift)
add_test(NAME rock_failure_index COMMAND test_rock_failure_index)
add_test(NAME rock_failure_index_np2 COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -n 2 $<TARGET_FILE:test_rock_failure_index>)
set_tests_properties(rock_failure_index rock_failure_index_np2 PROPERTIES ENVIRONMENT "${RIFT_TEST_ENV}" LABELS unit)
