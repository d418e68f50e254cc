# uchile_sim_model: the multibody description (description.h) and its URDF loader, shared by the
# simulator's physics, rendering and kinematics. urdfdom and assimp stay private to it.
if(NOT TARGET PkgConfig::URDFDOM)
  pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
endif()
find_package(assimp REQUIRED)

add_library(uchile_sim_model
  description.cc
  load_urdf.cc)
target_include_directories(uchile_sim_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uchile_sim_model
  PUBLIC uchile_common Eigen3::Eigen
  PRIVATE PkgConfig::URDFDOM assimp::assimp uchile_warnings)

add_subdirectory(test)
