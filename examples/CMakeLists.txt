# Example programs; each also runs as a ctest that checks what it demonstrates.
if(KINEGEN_BUILD_TESTS)
  add_subdirectory(ur5_resolved_rate)
endif()
