# Throughput benchmark (not a ctest test): `cmake --build <build> --target bench`.
# Runs the Rift dam break benchmark and the bare single-core water ceiling (ceiling.cxx, target bench_ceiling),
# alternating them, then the whole 1 s run, and writes ${CMAKE_CURRENT_BINARY_DIR}/bench.csv.
add_executable(bench_dambreak bench_dambreak.cxx)
target_link_libraries(bench_dambreak PRIVATE rift)
# the bare ceilings (ceiling.cxx): plain C++, no PETSc, built like the library (-O3, the same instruction set)
add_executable(bench_ceiling ceiling.cxx)
target_compile_options(bench_ceiling PRIVATE ${RIFT_ISA_FLAGS})

set(RIFT_BENCH_ARGS "" CACHE STRING "Extra arguments of tests/bench/run_bench.sh (e.g. --reps 5 --np 2)")
separate_arguments(_rift_bench_args UNIX_COMMAND "${RIFT_BENCH_ARGS}")
set(RIFT_BENCH_TUNNEL_ARGS "" CACHE STRING "Extra arguments of tests/bench/run_bench_tunnel.sh (e.g. --reps 3 --full-reps 3, --no-full)")
separate_arguments(_rift_bench_tunnel_args UNIX_COMMAND "${RIFT_BENCH_TUNNEL_ARGS}")

add_custom_target(bench
  COMMAND ${CMAKE_COMMAND} -E env
          OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
          bash ${CMAKE_CURRENT_SOURCE_DIR}/run_bench.sh
          --bench $<TARGET_FILE:bench_dambreak> --ceiling $<TARGET_FILE:bench_ceiling> --tutorial $<TARGET_FILE:ex2_dambreak>
          --workdir ${CMAKE_CURRENT_BINARY_DIR} --mpiexec ${MPIEXEC_EXECUTABLE} ${_rift_bench_args}
  DEPENDS bench_dambreak bench_ceiling ex2_dambreak
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  USES_TERMINAL
  VERBATIM
  COMMENT "Rift dam break throughput vs the water ceiling")

# Parallel scaling (not a test): `cmake --build <build> --target bench_scaling`.
add_custom_target(bench_scaling
  COMMAND ${CMAKE_COMMAND} -E env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
          bash ${CMAKE_CURRENT_SOURCE_DIR}/run_scaling.sh --bench $<TARGET_FILE:bench_dambreak> --workdir ${CMAKE_CURRENT_BINARY_DIR}
          --mpiexec ${MPIEXEC_EXECUTABLE}
  DEPENDS bench_dambreak
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  USES_TERMINAL
  VERBATIM
  COMMENT "Rift dam break: strong scaling 1 -> 2 ranks, cost per particle-step vs N, halo volume on 4 and 8 ranks")

# Rock throughput (not a test): `cmake --build <build> --target bench_rock`: an intact 70k-particle
# rock block against the water and rock ceilings (ceiling.cxx), alternating.
add_executable(bench_rock_block bench_rock.cxx)
target_link_libraries(bench_rock_block PRIVATE rift)
add_custom_target(bench_rock
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_bench_rock.sh --bench $<TARGET_FILE:bench_rock_block> --ceiling $<TARGET_FILE:bench_ceiling> --workdir ${CMAKE_CURRENT_BINARY_DIR}
  DEPENDS bench_rock_block bench_ceiling
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  USES_TERMINAL
  VERBATIM
  COMMENT "Rift rock block throughput vs the water and rock ceilings")

# Karst tunnel cost (not a test): `cmake --build <build> --target bench_tunnel` times the paper-resolution
# tunnel (dp 0.2 m), windows and the full 2 s run on 1 and 2 ranks, against the ceilings of the same run, with -log_view.
add_executable(bench_tunnel bench_tunnel.cxx)
target_link_libraries(bench_tunnel PRIVATE rift)
add_custom_target(bench_tunnel_run
  COMMAND ${CMAKE_COMMAND} -E env MPIEXEC=${MPIEXEC_EXECUTABLE}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/run_bench_tunnel.sh --bench $<TARGET_FILE:bench_tunnel> --tutorial $<TARGET_FILE:ex13_tunnel>
          --ceiling $<TARGET_FILE:bench_ceiling> --workdir ${CMAKE_CURRENT_BINARY_DIR} ${_rift_bench_tunnel_args}
  DEPENDS bench_tunnel bench_ceiling ex13_tunnel
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  USES_TERMINAL
  VERBATIM
  COMMENT "Rift karst tunnel (paper resolution) on 1 and 2 ranks vs the ceilings")
# what sleeping far-field rock costs in accuracy against the time it saves, at dp 0.5 and 0.2 m (docs/performance.md)
add_custom_target(tunnel_sleep_study
  COMMAND ${CMAKE_COMMAND} -E env MPIEXEC=${MPIEXEC_EXECUTABLE}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/run_sleep_study.sh --tutorial $<TARGET_FILE:ex13_tunnel> --workdir ${CMAKE_CURRENT_BINARY_DIR}/sleep_study
  DEPENDS ex13_tunnel
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  USES_TERMINAL
  VERBATIM
  COMMENT "Sleeping far-field rock: accuracy against wall time, on and off, dp 0.5 and 0.2 m")

# Mixed-precision trial (not a test): `cmake --build <build> --target bench_precision` times the rock pair sums
# with double and with float pair arithmetic on the same state and prints their difference (docs/performance.md).
add_executable(bench_precision precision.cxx)
target_compile_options(bench_precision PRIVATE ${RIFT_ISA_FLAGS} -fopenmp-simd -fno-math-errno)
add_custom_target(bench_precision_run COMMAND bench_precision -n 270 -hdp 1.0 -reps 5 DEPENDS bench_precision)
