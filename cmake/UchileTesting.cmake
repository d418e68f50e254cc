# Test and benchmark helpers. Every test carries an area label (protocol, sim,
# motion, vision, localization, strategy, tools) and a kind label (unit,
# integration, regression; benchmark for the smoke runs of benchmarks), so
# `ctest -L protocol` shows one area's evidence.
include(GoogleTest)

# uchile_add_test(<name> SOURCES <src>... LABELS <label>... [LIBS <lib>...] [TIMEOUT s] [SERIAL])
function(uchile_add_test name)
  cmake_parse_arguments(ARG "SERIAL" "TIMEOUT" "SOURCES;LABELS;LIBS" ${ARGN})
  if(NOT ARG_LABELS)
    message(FATAL_ERROR "uchile_add_test(${name}): give an area and a kind label")
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  # A sanitized Debug build (preset asan) runs Eigen-heavy tests 100-300 times
  # slower than the optimized one (one monte_carlo_lines_test test: 0.85 s against 175 s of CPU).
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
    math(EXPR ARG_TIMEOUT "${ARG_TIMEOUT} * 5")
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main uchile_warnings)
  target_compile_definitions(${name} PRIVATE
    UCHILE_SOURCE_ROOT="${UCHILE_SOURCE_ROOT}" UCHILE_BINARY_ROOT="${CMAKE_BINARY_DIR}")
  # One LABELS entry per label: gtest_discover_tests flattens a list value
  # (CMake issue 17812), and repeated LABELS entries add up.
  set(props TIMEOUT ${ARG_TIMEOUT})
  foreach(label IN LISTS ARG_LABELS)
    list(APPEND props LABELS ${label})
  endforeach()
  if(ARG_SERIAL)
    list(APPEND props RUN_SERIAL TRUE)
  endif()
  gtest_discover_tests(${name} PROPERTIES ${props} DISCOVERY_TIMEOUT 30)
endfunction()

# uchile_add_benchmark(<name> SOURCES <src>... LABELS <area> [LIBS <lib>...] [SMOKE_ARGS <arg>...] [NETNS])
# Builds a Google Benchmark program and registers a smoke run in ctest (label
# `benchmark`) so that every benchmark keeps compiling and running. NETNS runs
# it inside tools/netns-run (benchmarks that start LCM processes).
function(uchile_add_benchmark name)
  if(NOT UCHILE_BUILD_BENCHMARKS)
    return()
  endif()
  cmake_parse_arguments(ARG "NETNS" "" "SOURCES;LABELS;LIBS;SMOKE_ARGS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark uchile_warnings)
  target_compile_definitions(${name} PRIVATE
    UCHILE_SOURCE_ROOT="${UCHILE_SOURCE_ROOT}" UCHILE_BINARY_ROOT="${CMAKE_BINARY_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  set(runner)
  if(ARG_NETNS)
    set(runner ${UCHILE_SOURCE_ROOT}/tools/netns-run)
  endif()
  add_test(NAME ${name}.smoke COMMAND ${runner} $<TARGET_FILE:${name}> ${ARG_SMOKE_ARGS})
  set_tests_properties(${name}.smoke PROPERTIES LABELS "benchmark;${ARG_LABELS}" TIMEOUT 300 RUN_SERIAL TRUE)
endfunction()
