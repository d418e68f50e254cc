# Cross-package tests: integration (several real processes over LCM, inside
# tools/netns-run) and the protocol benchmark.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# uchile_add_process_test(<name> <script> LABELS ...): a Python test of real processes.
function(uchile_add_process_test name script)
  cmake_parse_arguments(ARG "" "TIMEOUT" "LABELS" ${ARGN})
  add_test(NAME ${name}
           COMMAND ${UCHILE_SOURCE_ROOT}/tools/netns-run ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${script})
  set_tests_properties(${name} PROPERTIES
    LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT} RUN_SERIAL TRUE
    ENVIRONMENT "UCHILE_BIN=${CMAKE_BINARY_DIR}/bin;UCHILE_ROOT=${UCHILE_SOURCE_ROOT};PYTHONDONTWRITEBYTECODE=1")
endfunction()

uchile_add_process_test(integration.lockstep integration/lockstep_test.py LABELS protocol integration TIMEOUT 300)
uchile_add_process_test(integration.failures integration/failure_test.py LABELS protocol integration TIMEOUT 120)
uchile_add_process_test(integration.determinism integration/determinism_test.py LABELS protocol regression TIMEOUT 180)
uchile_add_process_test(integration.log_replay integration/log_replay_test.py LABELS protocol tools integration TIMEOUT 180)
if(TARGET uchile-match)
  uchile_add_process_test(integration.match integration/match_test.py LABELS sim integration regression TIMEOUT 600)
  uchile_add_process_test(integration.motion integration/motion_test.py LABELS motion integration TIMEOUT 300)
  uchile_add_process_test(integration.localization integration/localization_test.py
    LABELS localization integration TIMEOUT 900)
  uchile_add_process_test(integration.strategy integration/strategy_test.py
    LABELS strategy integration TIMEOUT 1200)
endif()
# The learning interface (uchilsim-learn) and the learning tools (tools/learning).
if(TARGET uchilsim-learn)
  uchile_add_process_test(integration.learning_protocol integration/learning_protocol_test.py
    LABELS sim integration TIMEOUT 300)
  uchile_add_process_test(integration.learning_tools integration/learning_tools_test.py
    LABELS tools integration TIMEOUT 400)
  # The issue-9 figures at full size: minutes (ctest -L slow -R learning_results).
  uchile_add_process_test(integration.learning_results integration/learning_results_test.py
    LABELS tools regression slow TIMEOUT 3600)
  # Trial throughput, 2 Ray workers against 1 in the same run (prints JSON; no timed assertion).
  add_test(NAME benchmark.learning_parallel
           COMMAND ${Python3_EXECUTABLE} ${UCHILE_SOURCE_ROOT}/tools/learning/bench_parallel.py
                   --backend ray --workers 2 --trials 4 --rounds 1 --seconds 1)
  set_tests_properties(benchmark.learning_parallel PROPERTIES LABELS "tools;benchmark" TIMEOUT 300
    ENVIRONMENT "UCHILSIM_LEARN=${CMAKE_BINARY_DIR}/bin/uchilsim-learn;PYTHONDONTWRITEBYTECODE=1")
endif()

add_subdirectory(benchmark)
add_subdirectory(vision)
