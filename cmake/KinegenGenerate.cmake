# kinegen_generate(<target> SPEC <robot.yaml> [OUTPUT_DIR <dir>])
# kinegen_generate(<target> SPEC <robot.urdf> [BASE <link>] [TIP <link>] [NAME <name>]
#                  [SNAP <tolerance>] [OUTPUT_DIR <dir>])
#
# Generates kinegen/robots/<name>.hpp and <name>_spec.hpp from a robot spec or a URDF file (the
# chain from BASE to TIP; defaults: the root link and the only leaf) at build time, and
# defines <target>, an INTERFACE library whose include path holds them (it links kinegen::runtime
# too). The headers are regenerated when the spec or the generator changes. A bad spec fails the
# build with the generator's message; previously generated files stay as they were (each file is
# written to a temporary and renamed into place only when complete).
function(kinegen_generate target)
  cmake_parse_arguments(KG "" "SPEC;OUTPUT_DIR;BASE;TIP;NAME;SNAP" "" ${ARGN})
  if(NOT KG_SPEC)
    message(FATAL_ERROR "kinegen_generate(${target}): SPEC <robot.yaml> is required")
  endif()
  get_filename_component(spec "${KG_SPEC}" ABSOLUTE)
  if(NOT EXISTS "${spec}")
    message(FATAL_ERROR "kinegen_generate(${target}): spec '${spec}' does not exist")
  endif()
  set(import_options "")
  if(spec MATCHES "\\.urdf$")
    foreach(option BASE TIP NAME SNAP)
      if(DEFINED KG_${option})
        string(TOLOWER "${option}" flag)
        list(APPEND import_options "--${flag}" "${KG_${option}}")
      endif()
    endforeach()
    if(KG_NAME)
      set(robot "${KG_NAME}")
    else()
      # <robot name> as the generator turns it into an identifier (lower case, runs of other
      # characters one '_', none at either end, "robot_" before a leading digit).
      file(STRINGS "${spec}" name_line REGEX "<robot[ \t][^>]*name=[\"'][^\"']*[\"']" LIMIT_COUNT 1)
      string(REGEX REPLACE ".*<robot[ \t][^>]*name=[\"']([^\"']*)[\"'].*" "\\1" written "${name_line}")
      string(TOLOWER "${written}" robot)
      string(REGEX REPLACE "[^a-z0-9]+" "_" robot "${robot}")
      string(REGEX REPLACE "^_+|_+$" "" robot "${robot}")
      if(NOT robot MATCHES "^[a-z]")
        set(robot "robot_${robot}")
      endif()
      if(NOT name_line)
        message(FATAL_ERROR "kinegen_generate(${target}): no <robot name=\"...\"> on one line in "
                            "${spec}; give NAME <name>")
      endif()
    endif()
  else()
    foreach(option BASE TIP NAME SNAP)
      if(DEFINED KG_${option})
        message(FATAL_ERROR "kinegen_generate(${target}): ${option} applies to URDF files (*.urdf) only")
      endif()
    endforeach()
    # The header is named after the spec's `name:` field; the generator validates it properly.
    file(STRINGS "${spec}" name_line REGEX "^name:[ \t]*[a-z][a-z0-9_]*")
    string(REGEX REPLACE "^name:[ \t]*([a-z][a-z0-9_]*).*" "\\1" robot "${name_line}")
    if(NOT robot)
      message(FATAL_ERROR "kinegen_generate(${target}): no 'name: <robot>' line in ${spec}")
    endif()
  endif()
  if(NOT KG_OUTPUT_DIR)
    set(KG_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/${target}_generated")
  endif()
  set(outputs
    "${KG_OUTPUT_DIR}/kinegen/robots/${robot}.hpp"
    "${KG_OUTPUT_DIR}/kinegen/robots/${robot}_spec.hpp")
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND kinegen::kinegen generate "${spec}" ${import_options} -o "${KG_OUTPUT_DIR}" --quiet
    DEPENDS "${spec}" kinegen::kinegen
    COMMENT "kinegen: generating ${robot} from ${KG_SPEC}"
    VERBATIM)
  add_custom_target(${target}_generate DEPENDS ${outputs})
  add_library(${target} INTERFACE)
  target_include_directories(${target} INTERFACE "${KG_OUTPUT_DIR}")
  target_link_libraries(${target} INTERFACE kinegen::runtime)
  add_dependencies(${target} ${target}_generate)
endfunction()
