# ex10: hydraulic fracturing, two water-filled flaws under uniaxial compression (paper §3; UCS at the flaw pressure)
# The tutorial runs at dp = 1.6 mm (twice the paper's 0.8 mm) to stay within about a minute on one core.
add_executable(ex10_hydrofrac ex10_hydrofrac.cxx)
target_link_libraries(ex10_hydrofrac PRIVATE rift)
rift_tutorial(ex10_hydrofrac ex10_hydrofrac 1 "-rift_dp 1.6e-3")
rift_tutorial(ex10_hydrofrac_np2 ex10_hydrofrac 2 "-rift_dp 1.6e-3")
# Calibration self-test (TAO pounders): the targets are the model's own E_app and UCS at c = 24 MPa, R_t = 18 MPa,
# E = 6 GPa; the calibration starts 12.5 % low in strength and 10 % high in E and must recover all three within 2 %.
# dp = 3.2 mm (about 1 s per evaluation) and P = 0: at this resolution the sudden 4 MPa flaw pressure cracks the
# flaw tips or not depending on a few percent of strength, which makes E_app jump between 3.6 and 5.4 GPa; at
# P = 0 the UCS grows smoothly with the strength and E_app linearly with E.
rift_tutorial(ex10_hydrofrac_calibrate ex10_hydrofrac 1 "-rift_dp 3.2e-3 -rift_hydrofrac_pressure 0 -hf_calibrate -hf_calibrate_tie -hf_calibrate_E -hf_calibrate_truth 24e6,18e6,6e9 -hf_calibrate_start 21e6,15.75e6,6.6e9 -hf_calibrate_rtol 0.002 -hf_calibrate_max_evals 20 -hf_calibrate_monitor 0")
# The same self-test on the ensemble mean (-hf_calibrate_ensemble 3: every evaluation the mean of 3 runs with a 1 %
# lattice jitter, seeds 1-3; issue 14 item 5).  The targets must be met within 2 %; the truth is recovered within 5 %
# only: the ensemble-mean UCS at this dp moves in steps with c (c 22.95 and 22.93 MPa gave 25.08 and 25.88 MPa, 3 %
# apart), so c is fixed no better than that (docs/flaws.md).
rift_tutorial(ex10_hydrofrac_calibrate_ensemble ex10_hydrofrac 1 "-rift_dp 3.2e-3 -rift_hydrofrac_pressure 0 -hf_calibrate -hf_calibrate_tie -hf_calibrate_E -hf_calibrate_truth 24e6,18e6,6e9 -hf_calibrate_start 21e6,15.75e6,6.6e9 -hf_calibrate_rtol 0.002 -hf_calibrate_max_evals 20 -hf_calibrate_monitor 0 -hf_calibrate_ensemble 3 -hf_calibrate_recover_tol 0.05")
# Stability past failure: sealed flaws at P = 5 MPa, the highest of 4, 5, 6, 7, 8 MPa that this sample takes in
# the pressurisation (docs/flaws.md: from 6 MPa on the pumped flaws crack it before the loading), no stop at the
# peak, run to 1.6 ms (about four times the failure strain): finite state, water count and mass, no water inside
# intact rock, P within 5 % at the start of the loading.
rift_tutorial(ex10_hydrofrac_P5_past_failure ex10_hydrofrac 1 "-rift_dp 1.6e-3 -rift_hydrofrac_pressure 5e6 -hf_stop_fraction 0 -ts_max_time 1.6e-3 -hf_csv none -hf_cracks_csv none")
# The pressurised start (docs/flaws.md): every run above prints and checks the mean flaw-water pressure over the first
# 10 us of the loading (P +- 5 %); ex10_hydrofrac is P = 4 MPa sealed.
# The held flaws at 4 MPa, and the hard case: 8 MPa held past failure (the pump drives hydraulic fractures).  8 MPa
# lies above the sample's breakdown pressure, so it is pressurised without failure (-rift_relax_failure 0): the
# overstressed flaw tips break as the loading starts.
rift_tutorial(ex10_hydrofrac_P4_hold ex10_hydrofrac 1 "-rift_dp 1.6e-3 -rift_hydrofrac_flaw hold -hf_csv none -hf_cracks_csv none")
rift_tutorial(ex10_hydrofrac_P8_hold_past_failure ex10_hydrofrac 1 "-rift_dp 1.6e-3 -rift_hydrofrac_pressure 8e6 -rift_hydrofrac_flaw hold -rift_relax_failure 0 -hf_stop_fraction 0 -ts_max_time 1.6e-3 -hf_csv none -hf_cracks_csv none")
# Above the breakdown pressure the pressurisation with failure on (the scene's default) cannot come to rest (a crack
# runs from the pumped flaw to the sample's side): the run must stop with the message that says why and what to do.
add_test(NAME ex10_hydrofrac_P8_breakdown COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ex10_hydrofrac> -rift_dp 1.6e-3 -rift_hydrofrac_pressure 8e6 -rift_relax_time 2.5e-3 -hf_csv none -hf_cracks_csv none" "-DREGEX=did not bring the largest speed below.*Failure was on in the pre-stage" -P ${PROJECT_SOURCE_DIR}/tests/check_error.cmake)
set_tests_properties(ex10_hydrofrac_P8_breakdown PROPERTIES LABELS tutorial)
# The check can fail: without the pre-stage (the water at P in unstressed rock) the sealed flaws lose most of P within
# microseconds (4 -> 1.8 MPa averaged over the first 10 us): the check must say FAIL.
add_test(NAME tutorial_ex10_hydrofrac_sudden_sealed_fails COMMAND $<TARGET_FILE:ex10_hydrofrac> -rift_dp 1.6e-3 -rift_hydrofrac_prestage 0 -hf_csv none -hf_cracks_csv none)
set_tests_properties(tutorial_ex10_hydrofrac_sudden_sealed_fails PROPERTIES LABELS tutorial PASS_REGULAR_EXPRESSION "check: mean flaw-water pressure over the first 10 us of the loading [0-9.]+ MPa, P 4 MPa \\(within 5 %; flaws sealed, sudden start\\): FAIL")
# Bad values stop with a clear message
foreach(bad "jitter;-rift_hydrofrac_jitter 0.3;-rift_hydrofrac_jitter 0.3 must lie in" "flawhold;-rift_hydrofrac_flaw sealed -rift_hydrofrac_hold_pressure 1;contradicts -rift_hydrofrac_flaw sealed" "relaxtime;-rift_relax_time 0;-rift_relax_time 0 switches off the pre-stage" "ramp;-rift_hydrofrac_prestage_ramp -1;-rift_hydrofrac_prestage_ramp -1.* must be finite" "drypre;-rift_hydrofrac_dry -rift_hydrofrac_prestage 1;-rift_hydrofrac_prestage pressurises the flaw water, but -rift_hydrofrac_dry" "sudden_relax;-rift_hydrofrac_prestage 0 -rift_relax_time 1e-3;asks for a pre-stage, but -rift_hydrofrac_prestage 0" "held_water;-rift_relax_water held;-rift_relax_water held takes the water's load off" "short_relax;-rift_relax_time 1e-4;ends the pre-stage before the ramp")
  list(GET bad 0 nm)
  list(GET bad 1 opts)
  list(GET bad 2 rx)
  add_test(NAME ex10_hydrofrac_bad_${nm} COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ex10_hydrofrac> -rift_dp 3.2e-3 ${opts}" "-DREGEX=${rx}" -P ${PROJECT_SOURCE_DIR}/tests/check_error.cmake)
endforeach()
# Dry flaws (no water, no water module): the sample must still fail under the loading, every check passing
add_test(NAME tutorial_ex10_hydrofrac_dry COMMAND $<TARGET_FILE:ex10_hydrofrac> -rift_dp 3.2e-3 -rift_hydrofrac_dry -hf_csv none -hf_cracks_csv none)
set_tests_properties(tutorial_ex10_hydrofrac_dry PROPERTIES LABELS tutorial PASS_REGULAR_EXPRESSION "check: the sample failed \\(peak reached, stress fell below half of it\\): PASS" FAIL_REGULAR_EXPRESSION "FAIL|ERROR")
# The paper's flaw pressures as options files (share/rift/cases/hydrofrac_P<P>MPa.opts, read by the hydrofrac study):
# each sets up its pressure (at dp 3.2 mm for speed)
foreach(P 0 4)
  add_test(NAME case_hydrofrac_P${P}MPa COMMAND $<TARGET_FILE:ex10_hydrofrac> -options_file ${PROJECT_SOURCE_DIR}/share/rift/cases/hydrofrac_P${P}MPa.opts -rift_dp 3.2e-3 -hf_csv none -hf_cracks_csv none)
  set_tests_properties(case_hydrofrac_P${P}MPa PROPERTIES LABELS tutorial PASS_REGULAR_EXPRESSION "flaw pressure P = ${P} MPa" FAIL_REGULAR_EXPRESSION "ERROR;WARNING!")
endforeach()
