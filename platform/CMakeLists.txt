# platform: the wire protocol (msgs/*.lcm), the bus, the lockstep runtime and
# the robot interface with its LCM and log-replay backends.
file(GLOB UCHILE_MSG_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/msgs/*.lcm)
uchile_lcm_types(uchile_msgs ${UCHILE_MSG_FILES})

add_library(uchile_platform
  bus.cc
  channels.cc
  lockstep.cc
  message_checks.cc
  process_group.cc
  robot_interface.cc
  run_recorder.cc)
target_include_directories(uchile_platform PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uchile_platform PUBLIC uchile_common uchile_msgs PRIVATE uchile_warnings)

add_subdirectory(test)
