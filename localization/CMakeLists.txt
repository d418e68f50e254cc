# localization: percepts + odometry -> robot pose and ball. So far dead reckoning,
# the pose EKF, single-landmark localization, MCL with sensor resetting (the
# self-localizer) and the ball EKF; wiring into the perceptual process comes with vision.
add_library(uchile_localization odometry_localizer.cc pose_ekf.cc single_landmark.cc monte_carlo.cc self_localizer.cc ball_ekf.cc line_model.cc)
target_include_directories(uchile_localization PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uchile_localization PUBLIC uchile_common PRIVATE uchile_warnings)
add_subdirectory(test)
