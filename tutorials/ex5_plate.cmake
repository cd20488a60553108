# ex5: oscillating cantilever plate (period vs beam theory)
add_executable(ex5_plate ex5_plate.cxx)
target_link_libraries(ex5_plate PRIVATE rift)
target_compile_definitions(ex5_plate PRIVATE RIFT_DATA_DIR="${RIFT_DATA}")
