# motion: what drives the joints in the 8 ms loop: leg kinematics, the
# microinstruction engine, the parametric walk, itineraries (kicks, get-ups),
# head control, odometry; the safe posture and the inclination estimate.
add_library(uchile_motion safe_posture.cc inclination_estimator.cc leg_kinematics.cc microinstruction.cc gait.cc walk.cc
  head_control.cc itinerary.cc motion_engine.cc motion_script.cc)
target_include_directories(uchile_motion PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uchile_motion PUBLIC uchile_common PRIVATE uchile_warnings)
add_subdirectory(test)

# Compute time per 8 ms frame (goal: under 20 us median).
uchile_add_benchmark(motion_benchmark SOURCES motion_benchmark.cc LABELS motion LIBS uchile_motion
  SMOKE_ARGS --benchmark_min_time=0.05)
