# Studies: custom targets that are neither part of `all` nor of ctest.
#   cmake --build <build> --target accuracy   -> <build>/accuracy/accuracy.{csv,md,png}
#   cmake --build <build> --target hydrofrac  -> <build>/hydrofrac/: ex10 at P = 0, 4, 8 MPa, hydrofrac.{csv,md},
#                                                stress_strain.png, cracks.png, cracks_P<p>.png
#   cmake --build <build> --target hydrofrac_sensitivity -> <build>/accuracy/hydrofrac_sensitivity.{csv,md,png}
#                                                (dp x h/dp at P = 4 MPa; 20-30 min of one core)
# Include from the top-level CMakeLists.txt after add_subdirectory(tutorials):
#   include(cmake/RiftStudies.cmake)
# Options: RIFT_PYTHON (interpreter with matplotlib), RIFT_ACCURACY_ARGS (extra arguments of
# share/rift/accuracy.py, e.g. "--tank-res 10,15,20 --dambreak-res 15,20,25 --mpiexec-np 2"),
# RIFT_HYDROFRAC_ARGS and RIFT_HYDROFRAC_SENSITIVITY_ARGS (extra arguments of share/rift/hydrofrac_study.py
# pressures / sensitivity, e.g. "--dp 1.6e-3" or "--dp-list 1.6,1.2 --args=-rift_hydrofrac_hold_pressure --keep-going").

# The executables the studies run: add the target of a new case of share/rift/accuracy.py here.
set(RIFT_ACCURACY_TARGETS ex1_tank ex2_dambreak ex5_plate ex6_disc ex8_compression ex12_slit)

# A Python 3 with matplotlib: the first python3 in PATH may lack it (pyenv, venv), Debian's has it.
if(NOT RIFT_PYTHON)
  find_program(_rift_py_path python3)
  set(_rift_py_found "")
  foreach(_py ${_rift_py_path} /usr/bin/python3)
    if(_py AND EXISTS ${_py})
      execute_process(COMMAND ${_py} -c "import matplotlib" RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
      if(_rc EQUAL 0)
        set(_rift_py_found ${_py})
        break()
      endif()
    endif()
  endforeach()
  if(NOT _rift_py_found)
    set(_rift_py_found ${_rift_py_path})
    message(STATUS "Rift studies: no python3 with matplotlib found; the accuracy target will fail at the plot "
                   "(install python3-matplotlib, set RIFT_PYTHON, or add --no-plot to RIFT_ACCURACY_ARGS)")
  endif()
  set(RIFT_PYTHON ${_rift_py_found} CACHE FILEPATH "Python 3 (with matplotlib) for the Rift study scripts")
endif()
set(RIFT_ACCURACY_ARGS "" CACHE STRING "Extra arguments of share/rift/accuracy.py for the accuracy target")
separate_arguments(_rift_accuracy_args UNIX_COMMAND "${RIFT_ACCURACY_ARGS}")

set(_rift_accuracy_deps "")
foreach(_t ${RIFT_ACCURACY_TARGETS})
  if(TARGET ${_t})
    list(APPEND _rift_accuracy_deps ${_t})
  endif()
endforeach()

add_custom_target(accuracy
  COMMAND ${CMAKE_COMMAND} -E env
          OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
          ${RIFT_PYTHON} ${PROJECT_SOURCE_DIR}/share/rift/accuracy.py
          --bindir ${CMAKE_BINARY_DIR} --outdir ${CMAKE_BINARY_DIR}/accuracy
          --mpiexec ${MPIEXEC_EXECUTABLE} ${_rift_accuracy_args}
  DEPENDS ${_rift_accuracy_deps}
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  USES_TERMINAL
  VERBATIM
  COMMENT "Rift accuracy study -> ${CMAKE_BINARY_DIR}/accuracy")

# Hydraulic fracturing (ex10): the flaw-pressure study and the resolution sensitivity
set(RIFT_HYDROFRAC_ARGS "" CACHE STRING "Extra arguments of share/rift/hydrofrac_study.py pressures (hydrofrac target), e.g. --dp 1.6e-3")
set(RIFT_HYDROFRAC_SENSITIVITY_ARGS "" CACHE STRING "Extra arguments of share/rift/hydrofrac_study.py sensitivity (hydrofrac_sensitivity target)")
separate_arguments(_rift_hydrofrac_args UNIX_COMMAND "${RIFT_HYDROFRAC_ARGS}")
separate_arguments(_rift_hydrofrac_sens_args UNIX_COMMAND "${RIFT_HYDROFRAC_SENSITIVITY_ARGS}")
if(TARGET ex10_hydrofrac)
  add_custom_target(hydrofrac
    COMMAND ${CMAKE_COMMAND} -E env
            OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
            ${RIFT_PYTHON} ${PROJECT_SOURCE_DIR}/share/rift/hydrofrac_study.py pressures
            --exe $<TARGET_FILE:ex10_hydrofrac> --outdir ${CMAKE_BINARY_DIR}/hydrofrac
            --mpiexec ${MPIEXEC_EXECUTABLE} --keep-going ${_rift_hydrofrac_args}
    DEPENDS ex10_hydrofrac
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
    USES_TERMINAL
    VERBATIM
    COMMENT "Rift hydraulic-fracturing study (ex10 at P = 0, 4, 8 MPa) -> ${CMAKE_BINARY_DIR}/hydrofrac")
  add_custom_target(hydrofrac_sensitivity
    COMMAND ${CMAKE_COMMAND} -E env
            OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
            ${RIFT_PYTHON} ${PROJECT_SOURCE_DIR}/share/rift/hydrofrac_study.py sensitivity
            --exe $<TARGET_FILE:ex10_hydrofrac> --outdir ${CMAKE_BINARY_DIR}/accuracy
            --mpiexec ${MPIEXEC_EXECUTABLE} ${_rift_hydrofrac_sens_args}
    DEPENDS ex10_hydrofrac
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
    USES_TERMINAL
    VERBATIM
    COMMENT "Rift hydraulic-fracturing sensitivity (dp x h/dp at P = 4 MPa) -> ${CMAKE_BINARY_DIR}/accuracy/hydrofrac_sensitivity.*")
endif()

# The karst-tunnel study of Table 3 (12 cases, docs/physics.md §8.2): share/rift/tunnel_study.py runs ex13_tunnel per case
# and tabulates the hazard summaries (tunnel_study.md / .csv), checks the paper's trends (tunnel_trends.md) and draws
# per-scenario plots.  The paper's dp = 0.2 m takes hours per case: set RIFT_TUNNEL_STUDY_DP (0.5: about 5 minutes
# per case on one rank).  RIFT_TUNNEL_STUDY_SCALE is the factor S on Table 2's particle strengths (docs/tunnel.md,
# Particle strengths: with S = 1 no case cracks).
set(RIFT_TUNNEL_STUDY_DP 0.2 CACHE STRING "Particle spacing (m) of the tunnel_study target")
set(RIFT_TUNNEL_STUDY_NP 1 CACHE STRING "MPI ranks per case of the tunnel_study target")
set(RIFT_TUNNEL_STUDY_JOBS 2 CACHE STRING "Cases the tunnel_study target runs at once")
set(RIFT_TUNNEL_STUDY_SCALE 0.0666667 CACHE STRING "Factor S on Table 2's particle strengths in the tunnel_study target (-rift_tunnel_strength_scale)")
add_custom_target(tunnel_study
  COMMAND ${CMAKE_COMMAND} -E env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
          ${RIFT_PYTHON} ${PROJECT_SOURCE_DIR}/share/rift/tunnel_study.py run $<TARGET_FILE:ex13_tunnel> ${CMAKE_BINARY_DIR}/tunnel_study
          --dp ${RIFT_TUNNEL_STUDY_DP} --np ${RIFT_TUNNEL_STUDY_NP} --jobs ${RIFT_TUNNEL_STUDY_JOBS}
          --strength-scale ${RIFT_TUNNEL_STUDY_SCALE} --mpiexec ${MPIEXEC_EXECUTABLE}
  DEPENDS ex13_tunnel
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  USES_TERMINAL
  COMMENT "Rift karst-tunnel study (Table 3, 12 cases) -> ${CMAKE_BINARY_DIR}/tunnel_study/tunnel_study.*")
