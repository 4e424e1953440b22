add_library(testbed_cli
  args.cpp
  bench_command.cpp
  bench_kit.cpp
  check_report.cpp
  run_options.cpp
  experiment_baselines.cpp
  experiment_command.cpp
  crossval_command.cpp
  eval_command.cpp
  eval_options.cpp
  inspect_command.cpp
  keepaway_eval.cpp
  render_bench.cpp
  render_command.cpp
  report_command.cpp
  report/acrobot_report.cpp
  report/claim_measures.cpp
  report/claim_spec.cpp
  report/claim_tests.cpp
  report/claims.cpp
  report/doublepole_report.cpp
  report/experiment_results.cpp
  report/keepaway_report.cpp
  report/report_kit.cpp
  report/report_task.cpp
  report/report_markdown.cpp
  report/report_plots.cpp
  report/summary_stats.cpp
  task_commands.cpp
  task_options.cpp
  tasks/acrobot.cpp
  tasks/acrobot_bench.cpp
  tasks/acrobot_command.cpp
  tasks/doublepole.cpp
  tasks/keepaway.cpp
  tasks/keepaway_baselines.cpp
  tasks/keepaway_bench.cpp
  tasks/keepaway_command.cpp
  tasks/keepaway_crossval.cpp
  tasks_command.cpp
  learners_command.cpp
  train_bench.cpp
  train_command.cpp)
testbed_include_root(testbed_cli app ${CMAKE_CURRENT_SOURCE_DIR})
# PRIVATE toml++: the claims reader uses evolve/training/toml_fields.hpp, built in the same mode.
target_link_libraries(testbed_cli PUBLIC testbed_evolve testbed_render
  PRIVATE tomlplusplus::tomlplusplus)
# Where `crossval keepaway` looks for the rcssserver reference when --reference (and for
# the full-precision runs when --full-precision) is not given.
target_compile_definitions(testbed_cli PRIVATE
  TESTBED_DEFAULT_REFERENCE="${PROJECT_SOURCE_DIR}/../shared/reference/keepaway-rcss/data"
  TESTBED_DEFAULT_FULL_PRECISION="${PROJECT_SOURCE_DIR}/results/rcss-full-precision")

add_executable(testbed main.cpp)
target_link_libraries(testbed PRIVATE testbed_cli)
# build/testbed, whatever the build directory is called.
set_target_properties(testbed PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
