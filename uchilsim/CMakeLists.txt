# UCHILSIM: the simulator. ODE and OSMesa appear only below this folder.
#   model/    robot, field and ball descriptions from URDF (urdfdom)
#   physics/  ODE world: bodies, servos, contacts, ball
#   render/   OSMesa cameras: robot cameras (YUV), class images, overview
#   game/     game controller (2005 four-legged rules) and scenes
#   app/      the simulator process and the match runner
foreach(part model physics render game app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
