# UCHILSIM rendering: OSMesa (off-screen OpenGL, llvmpipe) cameras, ground-truth
# class images, overview pictures; the camera model and RGB -> YUV; PNG and MP4
# output (OpenCV). OSMesa is linked here and nowhere outside uchilsim/.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(assimp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)

add_library(uchile_sim_render
  camera_model.cc
  image_io.cc
  renderer.cc
  yuv.cc)
target_include_directories(uchile_sim_render PUBLIC ${PROJECT_SOURCE_DIR})
# The per-sample loops of the camera model and the YUV conversion run on every
# robot frame (250 per simulated second); -O3 lets GCC vectorise them (-O2 of
# RelWithDebInfo does not). Debug builds stay unoptimised. They decode no LCM
# message, so they keep strict aliasing (which uchile_msgs turns off for its
# users: cmake/LcmTypes.cmake); without it GCC does not vectorise them.
set_source_files_properties(camera_model.cc yuv.cc PROPERTIES COMPILE_OPTIONS
  "$<$<NOT:$<CONFIG:Debug>>:-O3;-fstrict-aliasing>")
# OpenCV and the GL headers are not ours to warn about.
target_include_directories(uchile_sim_render SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(uchile_sim_render
  PUBLIC uchile_common uchile_msgs Eigen3::Eigen
  PRIVATE PkgConfig::OSMESA assimp::assimp opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio
          uchile_warnings)

# render-demo: the README pictures (docs/images/overview.png, robot_camera.png).
add_executable(render-demo render_demo_main.cc)
target_compile_definitions(render-demo PRIVATE UCHILE_SOURCE_ROOT="${UCHILE_SOURCE_ROOT}")
target_link_libraries(render-demo PRIVATE uchile_sim_render uchile_sim_field uchile_sim_model uchile_warnings)
set_target_properties(render-demo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

uchile_add_test(render_test
  SOURCES test/renderer_test.cc test/camera_model_test.cc test/yuv_test.cc test/image_io_test.cc
          test/lsan_suppressions.cc
  LABELS sim unit
  LIBS uchile_sim_render uchile_sim_field uchile_sim_model)

uchile_add_benchmark(render_benchmark
  SOURCES render_benchmark.cc
  LABELS sim
  LIBS uchile_sim_render uchile_sim_field uchile_sim_model
  SMOKE_ARGS --benchmark_min_time=0.05)

# Its own program: it replaces the global operator new to count allocations.
uchile_add_test(render_allocation_test
  SOURCES test/render_allocation_test.cc test/lsan_suppressions.cc
  LABELS sim unit
  LIBS uchile_sim_render uchile_sim_field uchile_sim_model)
