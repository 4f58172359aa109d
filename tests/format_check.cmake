# Fails when a hand-written C++ source is not as clang-format (.clang-format) writes it, and names
# the files. generated/ is the generator's output, byte for byte, and is not reformatted; *.cpp.in
# templates are not C++ until configure_file fills in their @NAME@s.
#   cmake -DCLANG_FORMAT=... -DSOURCE_DIR=... -P format_check.cmake
set(sources)
foreach(dir generator runtime tests bench examples)
  file(GLOB_RECURSE found ${SOURCE_DIR}/${dir}/*.cpp ${SOURCE_DIR}/${dir}/*.hpp ${SOURCE_DIR}/${dir}/*.h)
  list(APPEND sources ${found})
endforeach()
list(SORT sources)
set(unformatted)
# One clang-format for all files (process start-up was most of the time); file by file only to
# name the ones that differ.
execute_process(COMMAND ${CLANG_FORMAT} --style=file --dry-run --Werror ${sources}
                WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE all_rc OUTPUT_QUIET ERROR_QUIET)
if(NOT all_rc EQUAL 0)
  foreach(f ${sources})
    execute_process(COMMAND ${CLANG_FORMAT} --style=file --dry-run --Werror ${f}
                    WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
    if(NOT rc EQUAL 0)
      file(RELATIVE_PATH rel ${SOURCE_DIR} ${f})
      list(APPEND unformatted ${rel})
    endif()
  endforeach()
  if(NOT unformatted)
    message(FATAL_ERROR "clang-format failed on the sources together (exit ${all_rc}) but on none alone")
  endif()
endif()
list(LENGTH sources n)
if(unformatted)
  list(JOIN unformatted "\n  " names)
  message(FATAL_ERROR "not clang-formatted (run clang-format -i on them):\n  ${names}")
endif()
message(STATUS "${n} sources clang-formatted")
