# Unit tests of motion/: safe posture and inclination estimate.
uchile_add_test(safe_posture_test SOURCES safe_posture_test.cc LABELS motion unit LIBS uchile_motion)
uchile_add_test(inclination_estimator_test SOURCES inclination_estimator_test.cc LABELS motion unit LIBS uchile_motion)

uchile_add_test(leg_kinematics_test SOURCES leg_kinematics_test.cc LABELS motion unit LIBS uchile_motion)
uchile_add_test(itinerary_test SOURCES itinerary_test.cc LABELS motion unit LIBS uchile_motion)
