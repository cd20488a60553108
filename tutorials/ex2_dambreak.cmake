# ex2: dam break (Martin & Moyce 1952; Koshizuka & Oka 1996): surge front against the experiments
add_executable(ex2_dambreak ex2_dambreak.cxx)
target_link_libraries(ex2_dambreak PRIVATE rift)
target_compile_definitions(ex2_dambreak PRIVATE RIFT_DATA_DIR="${RIFT_DATA}")
rift_tutorial(ex2_dambreak ex2_dambreak 1 "-rift_dambreak_nx 40")
# open faces (docs/boundaries.md): a short tank (L = 1.5 m) with walls at the column's height; the surge runs up the
# far wall and splashes over it, out of the open tank.  The particles and the mass in the domain plus those removed
# are what the scene made, and the same particles leave on 1 and 2 ranks (tests ranks_dambreak_splash_*)
set(RIFT_SPLASH_ARGS "-rift_dambreak_length 1.5 -rift_dambreak_tank_height 1 -rift_dambreak_nx 16 -ts_max_time 3 -dambreak_prefix splash")
rift_tutorial(ex2_dambreak_splash ex2_dambreak 1 ${RIFT_SPLASH_ARGS})
rift_tutorial(ex2_dambreak_splash_np2 ex2_dambreak 2 ${RIFT_SPLASH_ARGS})
