add_library(testbed_evolve
  evaluate.cpp
  rollout.cpp)
target_include_directories(testbed_evolve PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_evolve PUBLIC testbed_sims)
