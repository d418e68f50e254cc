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

add_subdirectory(benchmark)
add_subdirectory(vision)
