# Trajectory types: what an episode records, plain data plus the file format, no physics
# engine. render/ links only this target (and core below it).
add_library(testbed_trajectory
  acrobot.cpp
  doublepole.cpp
  file.cpp
  keepaway.cpp
  task_ids.cpp)
testbed_include_root(testbed_trajectory trajectory ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(testbed_trajectory PUBLIC testbed_core)
