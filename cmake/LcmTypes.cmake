# uchile_lcm_types(<target> <file.lcm>...): runs lcm-gen at build time and makes
# <target> an INTERFACE library whose include directory holds the generated
# C++ headers (<package>/<type>.hpp). Generated code is not ours to warn about,
# so it is included as a system directory.
function(uchile_lcm_types target)
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/lcmtypes)
  set(stamps)
  foreach(lcm_file IN LISTS ARGN)
    get_filename_component(abs ${lcm_file} ABSOLUTE)
    get_filename_component(name ${lcm_file} NAME_WE)
    # The package is read from the file so that the output path is known at configure time.
    file(STRINGS ${abs} package_line REGEX "^package[ \t]+[A-Za-z0-9_]+" LIMIT_COUNT 1)
    string(REGEX MATCH "^package[ \t]+([A-Za-z0-9_]+)" _ "${package_line}")
    set(package "${CMAKE_MATCH_1}")
    if(package STREQUAL "")
      message(FATAL_ERROR "${lcm_file}: no 'package <name>;' line")
    endif()
    set(header ${out_dir}/${package}/${name}.hpp)
    add_custom_command(
      OUTPUT ${header}
      COMMAND ${LCM_GEN} --cpp --cpp-hpath ${out_dir} ${abs}
      DEPENDS ${abs}
      COMMENT "lcm-gen ${name}.lcm"
      VERBATIM)
    list(APPEND stamps ${header})
  endforeach()
  add_custom_target(${target}_gen DEPENDS ${stamps})
  add_library(${target} INTERFACE)
  add_dependencies(${target} ${target}_gen)
  target_include_directories(${target} SYSTEM INTERFACE ${out_dir})
  target_link_libraries(${target} INTERFACE PkgConfig::LCM)
  # lcm_coretypes.h decodes a double by writing it through an int64_t pointer:
  # under strict aliasing the optimiser may read the double before (a decoded
  # localization_t came out all zeros at -O2). Every user of the types is built
  # without that assumption.
  target_compile_options(${target} INTERFACE -fno-strict-aliasing)
endfunction()
