# Physics tests of the itineraries in config/motions (real ODE through the Trial rig).
uchile_add_test(itinerary_physics_test SOURCES itinerary_physics_test.cc LABELS motion integration
                LIBS uchile_sim_itinerary_rig TIMEOUT 120)
