# motion: what drives the joints in the 8 ms loop. So far the safe posture,
# the body inclination estimate, microinstructions and itineraries (kicks,
# get-ups); the motion engine and walk come next.
add_library(uchile_motion safe_posture.cc inclination_estimator.cc leg_kinematics.cc microinstruction.cc
  itinerary.cc)
target_include_directories(uchile_motion PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uchile_motion PUBLIC uchile_common PRIVATE uchile_warnings)
add_subdirectory(test)
