# ex11: dam break through an elastic rubber gate (Antoci et al. 2007; coupling; free-end displacement)
# The tests run 2 particles through the gate (dp = 2.5 mm, the SPHinXsys water spacing) to t = 0.16 s,
# past the largest deflection (t = 0.13 s), in about 35 s on one core; the scene's default, 4
# particles (dp = 1.25 mm) to t = 0.4 s, takes about 11 minutes (docs/validation.md, "Dam break through an elastic gate").
add_executable(ex11_gate ex11_gate.cxx)
target_link_libraries(ex11_gate PRIVATE rift)
rift_tutorial(ex11_gate ex11_gate 1 "-rift_gate_nt 2 -ts_max_time 0.16 -gate_csv ex11_gate_tip.csv")
rift_tutorial(ex11_gate_np2 ex11_gate 2 "-rift_gate_nt 2 -ts_max_time 0.16 -gate_csv ex11_gate_np2_tip.csv")
# the mirror clamp (docs/bending.md, "The mirror clamp"), whose face here is horizontal, on 2 ranks
rift_tutorial(ex11_gate_mirror_clamp_np2 ex11_gate 2 "-rift_gate_nt 2 -ts_max_time 0.16 -rift_rock_clamp_mirror -gate_csv ex11_gate_mirror_clamp_np2_tip.csv")
