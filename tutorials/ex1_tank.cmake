# ex1: hydrostatic tank (Adami, Hu & Adams 2012): pressure profile against rho0 g (H - y), at rest after settling
add_executable(ex1_tank ex1_tank.cxx)
target_link_libraries(ex1_tank PRIVATE rift)
target_compile_definitions(ex1_tank PRIVATE RIFT_DATA_DIR="${RIFT_DATA}")
rift_tutorial(ex1_tank ex1_tank 1 "-rift_tank_nh 40 -ts_max_time 6")
