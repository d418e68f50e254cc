# match_report.py (what played matches' logs show) on a match folder its test writes.
add_test(NAME match_report.reads_kicks_penalties_and_pose_errors
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/match_report_test.py)
set_tests_properties(match_report.reads_kicks_penalties_and_pose_errors PROPERTIES
  LABELS "tools;strategy;unit" TIMEOUT 120 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
