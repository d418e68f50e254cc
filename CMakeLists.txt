cmake_minimum_required(VERSION 3.25)
project(uchile_legged VERSION 0.1.0 LANGUAGES C CXX)

# UChile Legged: the robot processes (perceptual, engine), the hardware
# abstraction layer and, from later issues on, UCHILSIM. See README.md and docs/.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(UCHILE_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(UCHILE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Warnings)
include(LcmTypes)
include(UchileTesting)

find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
if(UCHILE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
find_program(LCM_GEN lcm-gen REQUIRED)

enable_testing()

# Where the processes find models/ and config/ when run from the build tree.
set(UCHILE_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(common)
add_subdirectory(platform)
add_subdirectory(perception)
add_subdirectory(localization)
add_subdirectory(motion)
add_subdirectory(strategy)
add_subdirectory(apps)
add_subdirectory(uchilsim)
add_subdirectory(tools)
add_subdirectory(tests)
