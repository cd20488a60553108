# rock on many ranks: bitwise the same end state (stress, damage, contact history by global id)
rift_ranks_test(ranks_plate_1to3 3 -rift_scene plate -rift_plate_nh 4 -ts_max_time 0.05)
rift_ranks_test(restart_plate_2_to_3_ranks 3 -test restart -rift_scene plate -rift_plate_nh 4 -steps 300 -restart_sizes 2,3 -checkpoint restart_plate.h5)
# contact history (slots keyed by global id) on 1-3 ranks and across a restart on another rank count
rift_ranks_test(ranks_blocks_contact_1to3 3 -rift_scene blocks -ts_max_time 0.6)
rift_ranks_test(restart_blocks_1_to_3_ranks 3 -test restart -rift_scene blocks -steps 8000 -restart_sizes 1,3 -checkpoint restart_blocks.h5)
# cracking (kernel-broken bonds, damage) and broken particles in contact, through the peak load
rift_ranks_test(ranks_disc_cracking_1to3 3 -rift_scene disc -rift_disc_n 30 -ts_max_time 0.003)
rift_ranks_test(restart_disc_cracking_2_to_3_ranks 3 -test restart -rift_scene disc -rift_disc_n 30 -steps 5500 -restart_sizes 2,3 -checkpoint restart_disc.h5)
# the karst tunnel (water, rock, coupling, contact) with its contact store still empty at the checkpoint
rift_ranks_test(restart_tunnel_empty_contacts_1_to_2_ranks 2 -test restart -rift_scene tunnel -rift_dp 1.0 -rift_tunnel_thickness 5 -rift_tunnel_strength_reduction 0.6 -steps 200 -restart_sizes 1,2 -checkpoint restart_tunnel.h5)
# sleeping far-field rock (and cracked rock with contacts: the bond lists of the vectorised loop must not depend on
# what broke before a list build): the sleep decisions (and what they switch off) are the same on any rank count and across a
# restart on another; -expect_nonzero asleep makes sure that rock does sleep in the compared runs
rift_ranks_test(ranks_tunnel_sleep_1to3 3 -rift_scene tunnel -rift_dp 0.5 -rift_rock_sleep -rift_rock_sleep_stress 0.1 -ts_max_time 1e9 -ts_max_steps 100 -expect_nonzero asleep)
rift_ranks_test(restart_tunnel_sleep_2_to_3_ranks 3 -test restart -rift_scene tunnel -rift_dp 0.5 -rift_rock_sleep -rift_rock_sleep_stress 0.1 -steps 100 -restart_sizes 2,3 -checkpoint restart_tunnel_sleep.h5 -expect_nonzero asleep)
