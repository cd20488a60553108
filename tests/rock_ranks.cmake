# rock on many ranks: bitwise the same end state (stress, damage, contact history by global id)
rift_ranks_test(ranks_plate_1to3 3 -rift_scene plate -rift_plate_nh 4 -ts_max_time 0.05)
rift_ranks_test(restart_plate_2_to_3_ranks 3 -test restart -rift_scene plate -rift_plate_nh 4 -steps 300 -restart_sizes 2,3 -checkpoint restart_plate.h5)
