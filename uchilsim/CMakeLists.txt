# UCHILSIM: the simulator. ODE and OSMesa appear only below this folder.
#   model/    robot, field and ball descriptions from URDF (urdfdom)
#   physics/  ODE world: bodies, servos, contacts, ball
#   render/   OSMesa cameras: robot cameras (YUV), class images, overview
#   game/     game controller (2005 four-legged rules) and scenes
#   app/      the simulator process and the match runner
#   trial/    one robot in the physics, driven frame by frame (no processes)
# The 2005 field and the ball, built from models/field/field_2005.yaml.
add_library(uchile_sim_field model/field.cc)
target_include_directories(uchile_sim_field PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uchile_sim_field PUBLIC uchile_common Eigen3::Eigen PRIVATE uchile_warnings)
uchile_add_test(field_test SOURCES model/test/field_test.cc LABELS sim unit LIBS uchile_sim_field)

foreach(part model physics render game app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

# trial: one robot in the physics, frame by frame, without processes (motion
# tests, gait and kick tuning, the learning interface).
add_library(uchile_sim_trial trial/trial.cc)
target_include_directories(uchile_sim_trial PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uchile_sim_trial PUBLIC uchile_sim_physics uchile_sim_model uchile_sim_field PRIVATE uchile_warnings)
# The engine's motion loop on the trial (tests, walk-probe, the learning interface).
add_library(uchile_sim_motion_trial INTERFACE)
target_link_libraries(uchile_sim_motion_trial INTERFACE uchile_sim_trial uchile_motion)

# The itinerary rig (kicks and get-ups played in the physics and scored) and
# the tuner that runs it over seeds; the physics tests of the itineraries.
add_library(uchile_sim_itinerary_rig trial/itinerary_rig.cc)
target_include_directories(uchile_sim_itinerary_rig PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uchile_sim_itinerary_rig PUBLIC uchile_sim_trial uchile_motion PRIVATE uchile_warnings)
add_executable(itinerary-tuner trial/itinerary_tuner_main.cc)
target_link_libraries(itinerary-tuner PRIVATE uchile_sim_itinerary_rig uchile_warnings)
set_target_properties(itinerary-tuner PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_subdirectory(trial/test)

# learn: the learning interface on TCP (docs/learning-protocol.md): sessions
# (one simulator instance per client), the server and uchilsim-learn. Camera
# trials render through the match's camera pipeline and read simulator.yaml's
# camera period: uchile_sim_app.
add_library(uchile_sim_learn learn/learning_session.cc learn/learning_server.cc learn/trial_cameras.cc)
target_include_directories(uchile_sim_learn PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uchile_sim_learn PUBLIC uchile_sim_itinerary_rig uchile_sim_motion_trial uchile_sim_app
                      PRIVATE uchile_warnings)
find_package(Threads REQUIRED)
target_link_libraries(uchile_sim_learn PUBLIC Threads::Threads)
add_executable(uchilsim-learn learn/learn_main.cc)
target_compile_definitions(uchilsim-learn PRIVATE UCHILE_SOURCE_ROOT="${UCHILE_SOURCE_ROOT}")
target_link_libraries(uchilsim-learn PRIVATE uchile_sim_learn uchile_warnings)
set_target_properties(uchilsim-learn PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_subdirectory(learn/test)
