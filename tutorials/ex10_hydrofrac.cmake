# ex10: hydraulic fracturing, two water-filled flaws under uniaxial compression (paper §3; UCS at the flaw pressure)
# The tutorial runs at dp = 1.6 mm (twice the paper's 0.8 mm) to stay within about a minute on one core.
add_executable(ex10_hydrofrac ex10_hydrofrac.cxx)
target_link_libraries(ex10_hydrofrac PRIVATE rift)
rift_tutorial(ex10_hydrofrac ex10_hydrofrac 1 "-rift_dp 1.6e-3")
rift_tutorial(ex10_hydrofrac_np2 ex10_hydrofrac 2 "-rift_dp 1.6e-3")
