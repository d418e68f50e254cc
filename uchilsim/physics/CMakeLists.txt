# physics: the ODE world of UCHILSIM (bodies, servos, contacts, ball). Only
# uchilsim/ links ODE.
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)

add_library(uchile_sim_physics physics_params.cc physics_world.cc)
target_include_directories(uchile_sim_physics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uchile_sim_physics
  PUBLIC uchile_common Eigen3::Eigen
  PRIVATE PkgConfig::ODE uchile_warnings)

add_subdirectory(test)
