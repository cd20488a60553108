# Tutorials: each is a program with options and an expected output in output/.
# ctest runs them; the outputs are compared with petscdiff (numbers masked: every check prints
# PASS or FAIL, so a wrong value changes the text).
set(PETSCDIFF ${PETSC_DIR}/lib/petsc/bin/petscdiff)
set(RIFT_DATA ${PROJECT_SOURCE_DIR}/share/rift/data)

# rift_tutorial(NAME EXE NPROCS ARGS...): run and compare with output/NAME.out
function(rift_tutorial name exe np)
  add_test(NAME tutorial_${name}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${exe}> -DNP=${np} -DMPIEXEC=${MPIEXEC_EXECUTABLE}
            -DARGS=${ARGN} -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/output/${name}.out -DPETSCDIFF=${PETSCDIFF}
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${name}.log -P ${PROJECT_SOURCE_DIR}/cmake/RunTutorial.cmake)
  set_tests_properties(tutorial_${name} PROPERTIES LABELS tutorial PROCESSORS ${np}
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endfunction()

# every tutorial declares its program and its runs in a fragment beside its source: exN_name.cmake next to
# exN_name.cxx (the runs' arguments and what each checks, as PETSc's /*TEST*/ blocks do)
file(GLOB RIFT_TUTORIAL_FRAGMENTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(frag IN LISTS RIFT_TUTORIAL_FRAGMENTS)
  include(${frag})
endforeach()
