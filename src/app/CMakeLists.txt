add_library(testbed_cli
  acrobot_command.cpp
  args.cpp
  bench_command.cpp
  run_options.cpp
  experiment_baselines.cpp
  experiment_command.cpp
  crossval_command.cpp
  eval_acrobot.cpp
  eval_command.cpp
  eval_doublepole.cpp
  eval_keepaway.cpp
  inspect_command.cpp
  keepaway_command.cpp
  keepaway_eval.cpp
  render_bench.cpp
  render_command.cpp
  report_command.cpp
  report/experiment_results.cpp
  report/report_markdown.cpp
  report/report_plots.cpp
  report/summary_stats.cpp
  task_evals.cpp
  task_options.cpp
  tasks_command.cpp
  train_bench.cpp
  train_command.cpp)
target_include_directories(testbed_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(testbed_cli PUBLIC testbed_evolve testbed_render)
# Where `crossval keepaway` looks for the rcssserver reference when --reference is not given.
target_compile_definitions(testbed_cli PRIVATE
  TESTBED_DEFAULT_REFERENCE="${PROJECT_SOURCE_DIR}/../shared/reference/keepaway-rcss/data")

add_executable(testbed main.cpp)
target_link_libraries(testbed PRIVATE testbed_cli)
# build/testbed, whatever the build directory is called.
set_target_properties(testbed PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
