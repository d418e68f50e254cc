# common: joints, the robot model interface description, layered YAML config.
add_library(uchile_common
  config.cc
  joints.cc
  robot_model.cc)
target_include_directories(uchile_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uchile_common PUBLIC yaml-cpp PRIVATE uchile_warnings)

add_subdirectory(test)
