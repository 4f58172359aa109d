# kinegen_generate(<target> SPEC <robot.yaml> [OUTPUT_DIR <dir>])
#
# Generates kinegen/robots/<name>.hpp and <name>_spec.hpp from a robot spec at build time, and
# defines <target>, an INTERFACE library whose include path holds them (it links kinegen::runtime
# too). The headers are regenerated when the spec or the generator changes. A bad spec fails the
# build with the generator's message; previously generated files stay as they were (each file is
# written to a temporary and renamed into place only when complete).
function(kinegen_generate target)
  cmake_parse_arguments(KG "" "SPEC;OUTPUT_DIR" "" ${ARGN})
  if(NOT KG_SPEC)
    message(FATAL_ERROR "kinegen_generate(${target}): SPEC <robot.yaml> is required")
  endif()
  get_filename_component(spec "${KG_SPEC}" ABSOLUTE)
  if(NOT EXISTS "${spec}")
    message(FATAL_ERROR "kinegen_generate(${target}): spec '${spec}' does not exist")
  endif()
  # The header is named after the spec's `name:` field; the generator validates it properly.
  file(STRINGS "${spec}" name_line REGEX "^name:[ \t]*[a-z][a-z0-9_]*")
  string(REGEX REPLACE "^name:[ \t]*([a-z][a-z0-9_]*).*" "\\1" robot "${name_line}")
  if(NOT robot)
    message(FATAL_ERROR "kinegen_generate(${target}): no 'name: <robot>' line in ${spec}")
  endif()
  if(NOT KG_OUTPUT_DIR)
    set(KG_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/${target}_generated")
  endif()
  set(outputs
    "${KG_OUTPUT_DIR}/kinegen/robots/${robot}.hpp"
    "${KG_OUTPUT_DIR}/kinegen/robots/${robot}_spec.hpp")
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND kinegen::kinegen generate "${spec}" -o "${KG_OUTPUT_DIR}" --quiet
    DEPENDS "${spec}" kinegen::kinegen
    COMMENT "kinegen: generating ${robot} from ${KG_SPEC}"
    VERBATIM)
  add_custom_target(${target}_generate DEPENDS ${outputs})
  add_library(${target} INTERFACE)
  target_include_directories(${target} INTERFACE "${KG_OUTPUT_DIR}")
  target_link_libraries(${target} INTERFACE kinegen::runtime)
  add_dependencies(${target} ${target}_generate)
endfunction()
