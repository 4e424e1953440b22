find_package(GTest 1.12 REQUIRED)
include(GoogleTest)

add_executable(testbed_tests
  app/args_test.cpp
  app/claims_test.cpp
  app/cli_test.cpp
  app/cmaes_cli_test.cpp
  app/doublepole_cli_test.cpp
  app/experiment_cli_test.cpp
  app/kill_resume_test.cpp
  app/mpi_cli_test.cpp
  app/report_markdown_test.cpp
  app/render_cli_test.cpp
  app/task_registries_test.cpp
  app/train_cli_test.cpp
  evolve/cmaes_test.cpp
  evolve/experiment_test.cpp
  evolve/game_result_codec_test.cpp
  evolve/lgp_program_test.cpp
  evolve/neat_test.cpp
  evolve/rollout_test.cpp
  evolve/run_state_test.cpp
  evolve/sarsa_test.cpp
  evolve/sbb_team_test.cpp
  evolve/sbb_variation_test.cpp
  evolve/sharing_test.cpp
  evolve/train_config_test.cpp
  render/mp4_check_test.cpp
  render/render_scene_test.cpp
  sims/acrobot/crossval_test.cpp
  sims/acrobot/dynamics_test.cpp
  sims/acrobot/engine_test.cpp
  sims/acrobot/episode_test.cpp
  sims/acrobot/params_test.cpp
  sims/acrobot/start_states_test.cpp
  sims/core/atomic_file_test.cpp
  sims/core/config_test.cpp
  sims/core/dir_lock_test.cpp
  sims/core/equivalence_test.cpp
  sims/core/exclusive_use_test.cpp
  sims/core/json_file_test.cpp
  sims/core/rank_sum_test.cpp
  sims/core/rng_test.cpp
  sims/doublepole/doublepole_test.cpp
  sims/observation_bounds_test.cpp
  sims/task_registry_test.cpp
  sims/keepaway/calibration_test.cpp
  sims/keepaway/crossval_test.cpp
  sims/keepaway/episode_test.cpp
  sims/keepaway/perception_test.cpp
  sims/keepaway/referee_test.cpp
  sims/keepaway/decisions_test.cpp
  sims/keepaway/skills_test.cpp
  sims/keepaway/state_vars_test.cpp
  sims/keepaway/see_crossval_test.cpp
  sims/keepaway/vision_test.cpp
  sims/keepaway/world_test.cpp
  sims/trajectory/acrobot_test.cpp
  sims/trajectory/doublepole_test.cpp
  sims/trajectory/keepaway_test.cpp
  sims/trajectory/task_ids_test.cpp)
target_include_directories(testbed_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(testbed_tests PRIVATE testbed_cli GTest::gtest_main)
# The CLI tests run the real executable.
add_dependencies(testbed_tests testbed)
target_compile_definitions(testbed_tests PRIVATE
  TESTBED_BINARY="$<TARGET_FILE:testbed>"
  TESTBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(MPI_CXX_FOUND)
  target_compile_definitions(testbed_tests PRIVATE TESTBED_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  if(TESTBED_SANITIZE)
    target_compile_definitions(testbed_tests PRIVATE "TESTBED_LEAK_ENV=\"ASAN_OPTIONS=detect_leaks=0 \"")
  endif()
endif()
set(test_environment "")
if(TESTBED_SANITIZE)
  # The render tests and the testbed processes they start inherit this.
  set(test_environment "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endif()
gtest_discover_tests(testbed_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 ENVIRONMENT "${test_environment}")

# The fuzz stage (issue 16): at least 300 malformed inputs per reader, each of which must
# end with exit 2 and a message naming the file, within 10 s, by no signal. One test per
# reader; each runs two testbed processes at a time (PROCESSORS 2).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(reader config spec sbb-policy neat-policy sarsa-policy checkpoint keepaway-trajectory
               acrobot-trajectory doublepole-trajectory rcss-game-log rcss-command-log rcss-episode-log)
  add_test(NAME fuzz.${reader}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_readers.py
                   --testbed $<TARGET_FILE:testbed> --source ${PROJECT_SOURCE_DIR}
                   --reader ${reader} --work ${CMAKE_CURRENT_BINARY_DIR}/fuzz/${reader})
  set_tests_properties(fuzz.${reader} PROPERTIES TIMEOUT 600 PROCESSORS 2 LABELS fuzz
                       ENVIRONMENT "${test_environment}")
endforeach()

# The layers (issue 17): each target's include path reaches only the folders below it.
set(layer_targets "")
set(evolve_parts "")
foreach(part IN LISTS testbed_evolve_parts)
  list(APPEND evolve_parts testbed_evolve_${part})
endforeach()
foreach(t testbed_core testbed_trajectory testbed_sims testbed_render ${evolve_parts}
          testbed_evolve testbed_cli)
  list(APPEND layer_targets --target "${t}=$<JOIN:$<TARGET_PROPERTY:${t},INCLUDE_DIRECTORIES>,:>")
endforeach()
add_test(NAME layers.include_roots
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.py
                 --compiler ${CMAKE_CXX_COMPILER}
                 --implicit "$<JOIN:${CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES},:>" ${layer_targets})

# The tests of scripts/: tests/scripts/NAME_test.py with the testbed binary, the source
# tree and a work folder of its own, as scripts.NAME.
function(testbed_script_test name timeout)
  add_test(NAME scripts.${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/${name}_test.py
                   --testbed $<TARGET_FILE:testbed> --source ${PROJECT_SOURCE_DIR}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/scripts/${name})
  set_tests_properties(scripts.${name} PROPERTIES TIMEOUT ${timeout} ENVIRONMENT "${test_environment}")
endfunction()
# scripts/pump-agreement (issue 19) on NEAT networks built to be the pump and its opposite.
testbed_script_test(pump_agreement 120)
# scripts/batch-archive (issue 19): a tiny batch saved, restored and finished elsewhere.
testbed_script_test(batch_archive 300)
# scripts/compare-runs (issue 31): what counts as a reproduced run.
testbed_script_test(compare_runs 120)
# scripts/gather-see-log and the slice's see.log cut (issue 37).
testbed_script_test(see_log_scripts 60)
# The behaviour lock (issue 33): golden hashes of tiny runs of every learner x task pair,
# two tiny batches' reports and archived runs (about 13 s in Release).
testbed_script_test(behaviour_lock 300)
# testbed experiment --cooperate under a preempting scheduler (issue 32): 20 seeded kill
# schedules of four cooperating processes, each batch equal to one process's (about 25 s
# in Release on 2 cores; the sanitizer stage's binary is several times slower).
testbed_script_test(cooperate_faults 600)

# The Python module (issue 18): pytest on tests/python with the built package and the
# shared Gymnasium 1.3.0 on PYTHONPATH (the checker tests skip, saying why, without it).
if(TESTBED_PYTHON)
  set(shared_python ${PROJECT_SOURCE_DIR}/../shared/python)
  set(python_environment
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python:${shared_python};TESTBED_BINARY=$<TARGET_FILE:testbed>;TESTBED_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  add_test(NAME python.envs
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   --ignore=${CMAKE_CURRENT_SOURCE_DIR}/python/test_threads.py
                   ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.envs PROPERTIES TIMEOUT 300 ENVIRONMENT "${python_environment}")
  # Two threads x 10 000 steps, 50 repeats, on one vector environment (about 25 s on 2
  # idle cores): a test of its own, so it runs beside the others.
  add_test(NAME python.threads
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python/test_threads.py)
  set_tests_properties(python.threads PROPERTIES TIMEOUT 300 ENVIRONMENT "${python_environment}")
  # pip install and python3 -m build in a venv, reusing this build tree (seconds when it is
  # built; tests/packaging/check_install.py). Alone: building _testbed there relinks it when
  # the tree changed since the build (a new commit stamp), which must not happen under the
  # feet of the other Python tests.
  add_test(NAME python.install
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/packaging/check_install.py
                   --source ${PROJECT_SOURCE_DIR} --build ${CMAKE_BINARY_DIR}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/packaging --shared-python ${shared_python})
  set_tests_properties(python.install PROPERTIES TIMEOUT 480 RUN_SERIAL TRUE)
  # The learning example of docs/python.md at a tiny size, on both of its environments.
  add_test(NAME python.example
           COMMAND sh -c "set -e; for e in testbed/Acrobot-v1 testbed/Keepaway-v2; do '${Python3_EXECUTABLE}' '${PROJECT_SOURCE_DIR}/docs/examples/cross_entropy.py' --env $e --generations 2 --population 6 --episodes 1 | grep '^result: '; done")
  set_tests_properties(python.example PROPERTIES TIMEOUT 120 ENVIRONMENT "${python_environment}")
endif()
# The README is a front page (issue 34): the two commands, short parts lines, no histories.
add_test(NAME docs.front_page
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_front_page.py
                 ${PROJECT_SOURCE_DIR})

# A toy fourth task, kept as a test fixture: the one line outside its folder that names it.
add_subdirectory(fixtures/toy_task)
