# Vision scored on UCHILSIM frames against ground truth (issue 5), and its benchmark.
uchile_add_test(vision_scoring_test
  SOURCES vision_scoring_test.cc ../../uchilsim/render/test/lsan_suppressions.cc
  LABELS vision integration
  LIBS uchile_vision_frames
  TIMEOUT 600)

uchile_add_benchmark(vision_benchmark
  SOURCES vision_benchmark.cc
  LABELS vision
  LIBS uchile_vision_frames
  SMOKE_ARGS --benchmark_min_time=0.05)

# Percepts and localization estimates of a recorded log replayed through the perceptual process, against the
# stored expectation (regenerate: see the script's docstring).
uchile_add_process_test(regression.vision_replay replay_regression_test.py
  LABELS vision localization regression TIMEOUT 120)

# Motion segmentation on a stabilised background (report §2.5.3) on rendered frames.
uchile_add_test(motion_detector_test
  SOURCES motion_detector_test.cc ../../uchilsim/render/test/lsan_suppressions.cc
  LABELS vision integration
  LIBS uchile_vision_frames)

# The ball tracked through the Vision step while its colour cannot be seen (§2.5.3).
uchile_add_test(ball_tracking_test
  SOURCES ball_tracking_test.cc ../../uchilsim/render/test/lsan_suppressions.cc
  LABELS vision integration
  LIBS uchile_vision_frames)
