# common: joints, the robot model interface description, layered YAML config,
# URDF parsing (urdfdom: RobotModel reads the joint limits from the robot's URDF,
# RobotKinematics the legs', head's and camera's chains).
if(NOT TARGET PkgConfig::URDFDOM)
  pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
endif()

add_library(uchile_common
  config.cc
  field.cc
  joints.cc
  kinematics.cc
  robot_model.cc
  urdf_file.cc)
target_include_directories(uchile_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uchile_common PUBLIC yaml-cpp Eigen3::Eigen PRIVATE PkgConfig::URDFDOM uchile_warnings)

add_subdirectory(test)
