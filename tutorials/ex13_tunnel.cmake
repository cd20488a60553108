# ex13: water inrush into the Jigongling karst tunnel (paper §4, docs/physics.md §8.2): monitors, hazard summary, stages
add_executable(ex13_tunnel ex13_tunnel.cxx)
target_link_libraries(ex13_tunnel PRIVATE rift)
# Coarse runs (dp = 1 m, 5,700 particles; each well under a minute on one core).  The scene refuses a wall of fewer
# than two particle layers (at dp = D water squeezed through the intact wall), so at dp = 1 m these runs use
# D = 2 m: a regression check of the monitors, the summary and the rank independence (1 and 2 ranks must print
# the same), not of the paper's case (the main job runs D = 1 m at dp = 0.5 m).
rift_tutorial(ex13_tunnel ex13_tunnel 1 "-rift_dp 1.0 -rift_tunnel_thickness 2 -ts_max_time 1.5 -tunnel_monitor_interval 20 -tunnel_prefix ex13_tunnel")
rift_tutorial(ex13_tunnel_np2 ex13_tunnel 2 "-rift_dp 1.0 -rift_tunnel_thickness 2 -ts_max_time 1.5 -tunnel_monitor_interval 20 -tunnel_prefix ex13_tunnel_np2")
# Geostatic test: a thick (D = 5 m), strong (K = 0.6) wall must stay intact and quiet for 0.2 s: no crack, no water in
# the tunnel, rock and water speeds below 0.05 of the free-fall speed v_ff (the sudden excavation of the tunnel makes
# the rock ring at about sigma_v / (rho c_p) ~ 0.3-0.5 m/s, the elastic unloading wave; no damping is applied).
rift_tutorial(ex13_tunnel_geostatic ex13_tunnel 1 "-rift_dp 1.0 -rift_tunnel_thickness 5 -rift_tunnel_strength_reduction 0.6 -ts_max_time 0.2 -tunnel_expect_stable -tunnel_prefix ex13_tunnel_geostatic")
# Relaxed start (docs/starts.md): the reference case (D = 1 m, K = 1, R = 6 m, the paper's fill) at dp = 0.5 m after the
# relaxation pre-stage (failure off, damping 40 1/s, until no rock particle is faster than 1e-3 m/s and no water
# particle than 1e-2 m/s): the largest rock speed at t0 must be below 1e-3 m/s, and in the first 0.05 s after t0 no
# crack, no water in the tunnel, and rock and water slower than 0.005 v_ff = 0.07 m/s (the free surface keeps a few
# cm/s of noise).  Unrelaxed, the same case cracks at 0.004 s and its rock rings at ~0.3 m/s.
rift_tutorial(ex13_tunnel_relaxed ex13_tunnel 1 "-rift_dp 0.5 -rift_relax_time 3 -ts_max_time 0.05 -tunnel_expect_stable -tunnel_expect_relaxed -tunnel_quiet_fraction 0.005 -tunnel_prefix ex13_tunnel_relaxed")
# The same with the water held in the pre-stage ("sudden FSI activation": fixed and without load until t0, then
# its load comes on at once): no crack in [t0, t0 + 0.05 s], rock and water below 0.01 v_ff = 0.14 m/s.
rift_tutorial(ex13_tunnel_relaxed_held ex13_tunnel 1 "-rift_dp 0.5 -rift_relax_time 3 -rift_relax_water held -ts_max_time 0.05 -tunnel_expect_stable -tunnel_expect_relaxed -tunnel_quiet_fraction 0.01 -tunnel_prefix ex13_tunnel_relaxed_held")
# The paper's Table 3 cases as options files (share/rift/cases): each must set up the case it names (one step at
# dp 0.5 m; -rift_view prints the geometry and strengths as built), and a missing file is a clear error
file(GLOB RIFT_TUNNEL_CASES ${PROJECT_SOURCE_DIR}/share/rift/cases/tunnel_*.opts)
foreach(case IN LISTS RIFT_TUNNEL_CASES)
  get_filename_component(nm ${case} NAME_WLE)
  string(REGEX MATCH "D([0-9.]+)_K([0-9.]+)_R([0-9.]+)" _m ${nm})
  set(D ${CMAKE_MATCH_1})
  set(K ${CMAKE_MATCH_2})
  set(R ${CMAKE_MATCH_3})
  string(REPLACE "." "p" tn ${nm})
  add_test(NAME case_${tn} COMMAND $<TARGET_FILE:ex13_tunnel> -options_file ${case} -rift_dp 0.5 -ts_max_steps 1 -rift_view -tunnel_prefix ${CMAKE_CURRENT_BINARY_DIR}/case_${tn})
  string(REPLACE "." "\\." Dx ${D})
  string(REPLACE "." "\\." Kx ${K})
  string(REPLACE "." "\\." Rx ${R})
  set_tests_properties(case_${tn} PROPERTIES LABELS tutorial PASS_REGULAR_EXPRESSION "cave: radius R ${Rx}\\.? m, wall D ${Dx}\\.? m above the crown.*over K ${Kx}\\.?;" FAIL_REGULAR_EXPRESSION "ERROR;WARNING!")
endforeach()
# an options file with a mistyped option: the tutorial runs and says at its end which option it never used
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/case_typo.opts "-rift_scene tunnel\n-rift_tunnel_thicknes 2\n")
add_test(NAME case_unknown_option COMMAND $<TARGET_FILE:ex13_tunnel> -options_file ${CMAKE_CURRENT_BINARY_DIR}/case_typo.opts -rift_dp 0.5 -ts_max_steps 1 -tunnel_prefix ${CMAKE_CURRENT_BINARY_DIR}/case_typo)
set_tests_properties(case_unknown_option PROPERTIES LABELS badinput PASS_REGULAR_EXPRESSION "WARNING! 1 option given but never used .a typo, or an option of a module or scene this run does not have.:\nOption left: name:-rift_tunnel_thicknes value: 2")
add_test(NAME case_missing_file COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ex13_tunnel> -options_file ${PROJECT_SOURCE_DIR}/share/rift/cases/tunnel_D9_K9_R9.opts" "-DREGEX=[Uu]nable to open (the )?options file" -P ${PROJECT_SOURCE_DIR}/tests/check_error.cmake)
# a run interrupted after a checkpoint and restarted continues its CSV and history (the Table 3 study relies on it)
add_test(NAME tunnel_restart_continues_history COMMAND bash ${PROJECT_SOURCE_DIR}/tests/check_tunnel_restart.sh $<TARGET_FILE:ex13_tunnel> ${CMAKE_CURRENT_BINARY_DIR}/tunnel_restart)
set_tests_properties(tunnel_restart_continues_history PROPERTIES LABELS tutorial PASS_REGULAR_EXPRESSION "tunnel restart: PASS" FAIL_REGULAR_EXPRESSION "FAIL")
