# rock and contact bad input: a clear error naming the option and what to do
rift_error_test(bad_rock_poisson "Poisson's ratio 0.6 must lie in" ex5_plate -rift_rock_nu 0.6)
rift_error_test(bad_rock_modulus "Young's modulus -1. must be positive" ex5_plate -rift_rock_E -1)
rift_error_test(bad_rock_correction "Unknown option nosuch for -rift_rock_correction" ex5_plate -rift_rock_correction nosuch)
rift_error_test(bad_rock_artificial_stress "-rift_rock_artificial_stress 2. must lie in" ex5_plate -rift_rock_artificial_stress 2)
rift_error_test(bad_plate_geometry "must be positive" ex5_plate -rift_plate_thickness -0.01)
rift_error_test(rock_fixed_dt_too_large "exceeds the stable limit" ex5_plate -rift_plate_nh 4 -ts_adapt_type none -ts_dt 1e-3)
