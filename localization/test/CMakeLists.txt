# Unit tests of localization/.
uchile_add_test(pose2_test SOURCES pose2_test.cc LABELS localization unit LIBS uchile_localization)

uchile_add_test(pose_ekf_test SOURCES pose_ekf_test.cc LABELS localization unit LIBS uchile_localization)
uchile_add_test(single_landmark_test SOURCES single_landmark_test.cc LABELS localization unit LIBS uchile_localization)
uchile_add_test(monte_carlo_test SOURCES monte_carlo_test.cc LABELS localization unit LIBS uchile_localization)
uchile_add_test(ball_ekf_test SOURCES ball_ekf_test.cc LABELS localization unit LIBS uchile_localization)
uchile_add_test(line_model_test SOURCES line_model_test.cc LABELS localization unit LIBS uchile_localization)
uchile_add_test(monte_carlo_lines_test SOURCES monte_carlo_lines_test.cc LABELS localization unit LIBS uchile_localization)
# Its own program: it replaces the global operator new to count allocations.
uchile_add_test(localization_allocation_test SOURCES localization_allocation_test.cc LABELS localization unit LIBS uchile_localization)
