# Unit tests of motion/: safe posture and inclination estimate.
uchile_add_test(safe_posture_test SOURCES safe_posture_test.cc LABELS motion unit LIBS uchile_motion)
uchile_add_test(inclination_estimator_test SOURCES inclination_estimator_test.cc LABELS motion unit LIBS uchile_motion)

uchile_add_test(leg_kinematics_test SOURCES leg_kinematics_test.cc LABELS motion unit LIBS uchile_motion)
uchile_add_test(itinerary_test SOURCES itinerary_test.cc LABELS motion unit LIBS uchile_motion)

# Motion in UCHILSIM's physics (the Trial rig, no processes): walking goals,
# speed range, odometry drift.
uchile_add_test(walk_simulation_test SOURCES walk_simulation_test.cc LABELS motion integration
  LIBS uchile_sim_motion_trial)
uchile_add_test(motion_engine_test SOURCES motion_engine_test.cc LABELS motion unit LIBS uchile_motion)
# Its own program: it replaces the global operator new to count allocations.
uchile_add_test(motion_engine_allocation_test SOURCES motion_engine_allocation_test.cc LABELS motion unit
  LIBS uchile_motion)
# Kicks, get-ups and the dribble state through the engine, in the physics.
uchile_add_test(engine_simulation_test SOURCES engine_simulation_test.cc LABELS motion integration
  LIBS uchile_sim_motion_trial)
