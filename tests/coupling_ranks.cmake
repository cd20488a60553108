# water and rock coupled: bitwise on 1-3 ranks and across a restart on another rank count
rift_ranks_test(ranks_waterplate_coupling_1to3 3 -rift_scene waterplate -rift_waterplate_nt 3 -ts_max_time 0.05)
rift_ranks_test(restart_waterplate_2_to_3_ranks 3 -test restart -rift_scene waterplate -rift_waterplate_nt 3 -steps 600 -restart_sizes 2,3 -checkpoint restart_waterplate.h5)
