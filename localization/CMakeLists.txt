# localization: percepts + odometry -> robot pose and ball (report §3): planar
# poses, the pose EKF, single-landmark localization, MCL with sensor
# resetting and the line models (the self-localizer), the ball EKF, and
# Localization, the perceptual process's second half.
add_library(uchile_localization
  ball_ekf.cc
  line_model.cc
  localization.cc
  monte_carlo.cc
  pose2.cc
  pose_ekf.cc
  self_localizer.cc
  single_landmark.cc)
target_include_directories(uchile_localization PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uchile_localization PUBLIC uchile_common PRIVATE uchile_warnings)
add_subdirectory(test)
