# Tutorials: each is a program with options and an expected output in output/.
# ctest runs them; the outputs are compared with petscdiff (numbers masked: every check prints
# PASS or FAIL, so a wrong value changes the text).
set(PETSCDIFF ${PETSC_DIR}/lib/petsc/bin/petscdiff)
set(RIFT_DATA ${PROJECT_SOURCE_DIR}/share/rift/data)
foreach(ex ex1_tank ex2_dambreak ex3_embed ex4_channel)
  add_executable(${ex} ${ex}.cxx)
  target_link_libraries(${ex} PRIVATE rift)
  target_compile_definitions(${ex} PRIVATE RIFT_DATA_DIR="${RIFT_DATA}")
endforeach()

# rift_tutorial(NAME EXE NPROCS ARGS...): run and compare with output/NAME.out
function(rift_tutorial name exe np)
  add_test(NAME tutorial_${name}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${exe}> -DNP=${np} -DMPIEXEC=${MPIEXEC_EXECUTABLE}
            -DARGS=${ARGN} -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/output/${name}.out -DPETSCDIFF=${PETSCDIFF}
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${name}.log -P ${PROJECT_SOURCE_DIR}/cmake/RunTutorial.cmake)
  set_tests_properties(tutorial_${name} PROPERTIES LABELS tutorial PROCESSORS ${np}
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endfunction()

rift_tutorial(ex1_tank ex1_tank 1 "-rift_tank_nh 40 -ts_max_time 6")
rift_tutorial(ex2_dambreak ex2_dambreak 1 "-rift_dambreak_nx 40")
rift_tutorial(ex3_embed ex3_embed 1 "-ts_max_time 0.2")
rift_tutorial(ex4_channel ex4_channel 1 "-rift_channel_nh 20")

# rock tutorials: each declares its programs and runs in a fragment beside this file
file(GLOB RIFT_TUTORIAL_FRAGMENTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(frag IN LISTS RIFT_TUTORIAL_FRAGMENTS)
  include(${frag})
endforeach()
