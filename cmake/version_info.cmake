# Regenerates version_info.cpp on every build, so `testbed --version` names the commit the
# binary was really built from. The file is rewritten only when its text changes, so an
# unchanged commit costs no recompilation.
set(TESTBED_VERSION_CPP "${CMAKE_BINARY_DIR}/generated/version_info.cpp")
add_custom_target(testbed_version_info
  COMMAND ${CMAKE_COMMAND}
          -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DOUTPUT=${TESTBED_VERSION_CPP}
          -DVERSION=${PROJECT_VERSION}
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          -P ${CMAKE_SOURCE_DIR}/cmake/write_version_info.cmake
  BYPRODUCTS ${TESTBED_VERSION_CPP}
  COMMENT "Recording git commit for testbed --version"
  VERBATIM)
