# physics: the ODE world of UCHILSIM (bodies, servos, contacts, ball). Only
# uchilsim/ links ODE.
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)

add_library(uchile_sim_physics physics_params.cc physics_world.cc)
target_include_directories(uchile_sim_physics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uchile_sim_physics
  PUBLIC uchile_common Eigen3::Eigen
  PRIVATE PkgConfig::ODE uchile_warnings)

# Real-time factors: physics only, 1 robot and 8 (4 against 4) on the 2005 field.
uchile_add_benchmark(physics_benchmark SOURCES physics_benchmark.cc LABELS sim
  LIBS uchile_sim_physics uchile_sim_model uchile_sim_field
  SMOKE_ARGS --benchmark_min_time=0.01)

add_subdirectory(test)
