# ex2: dam break (Martin & Moyce 1952; Koshizuka & Oka 1996): surge front against the experiments
add_executable(ex2_dambreak ex2_dambreak.cxx)
target_link_libraries(ex2_dambreak PRIVATE rift)
target_compile_definitions(ex2_dambreak PRIVATE RIFT_DATA_DIR="${RIFT_DATA}")
rift_tutorial(ex2_dambreak ex2_dambreak 1 "-rift_dambreak_nx 40")
