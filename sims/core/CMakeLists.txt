add_library(testbed_core
  atomic_file.cpp
  dir_lock.cpp
  nesting.cpp
  config.cpp
  json_file.cpp
  parallel.cpp
  equivalence.cpp
  rank_sum.cpp
  rng.cpp
  ${TESTBED_VERSION_CPP})
add_dependencies(testbed_core testbed_version_info)
testbed_include_root(testbed_core core ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(testbed_core
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus)
find_package(Threads REQUIRED)
target_link_libraries(testbed_core PUBLIC Threads::Threads)
