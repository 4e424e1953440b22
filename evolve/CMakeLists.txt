# testbed_evolve: policies, learners and training, arranged by job. Each folder is an
# object library with its own include root (evolve/<folder>, cmake/include_root.cmake)
# that sees only the folders it links, below it (tests/layers checks it):
#
#   experiment  arenas        the experiment planner; per-task arenas and registrations
#        \      /    \
#       training    sbb neat sarsa cmaes (lgp)   the loop and its seams; the learners
#           |        /
#     distribution                               MPI, its supervisor, the game pool
#           |
#         play                                   policies, rollouts, policy files
#
# The learners and arenas sit above the training seams they implement, and the registries
# (training_learners.cpp, training_tasks.cpp) reach them only at link time through
# learner_list.hpp and trajectory/task_list.hpp, as the task registry does in sims/. All
# objects end up in the one static library testbed_evolve.

function(testbed_evolve_part folder)
  cmake_parse_arguments(PART "" "" "SOURCES;LINKS" ${ARGN})
  set(target testbed_evolve_${folder})
  add_library(${target} OBJECT ${PART_SOURCES})
  testbed_include_root(${target} evolve/${folder} ${CMAKE_CURRENT_SOURCE_DIR}/${folder})
  target_link_libraries(${target} PUBLIC ${PART_LINKS})
endfunction()

testbed_evolve_part(play LINKS testbed_sims
  SOURCES play/episode_stats.cpp play/policy_file.cpp play/rollout.cpp
          play/stored_policies.cpp)
testbed_evolve_part(distribution LINKS testbed_evolve_play
  SOURCES distribution/evaluate.cpp distribution/game_pool.cpp
          distribution/game_result_codec.cpp)
testbed_evolve_part(training LINKS testbed_evolve_distribution
  SOURCES training/arena.cpp training/progress.cpp training/reporters.cpp
          training/run_directory.cpp training/run_state.cpp training/toml_fields.cpp
          training/train_config.cpp training/trainer.cpp training/training_learners.cpp
          training/training_tasks.cpp)
testbed_evolve_part(experiment LINKS testbed_evolve_training
  SOURCES experiment/experiment.cpp)

testbed_evolve_part(lgp LINKS testbed_evolve_play SOURCES lgp/program.cpp)
testbed_evolve_part(sbb LINKS testbed_evolve_training testbed_evolve_lgp
  SOURCES sbb/model.cpp sbb/params.cpp sbb/policy_model.cpp sbb/population_json.cpp
          sbb/profiles.cpp sbb/sbb_learner.cpp sbb/sbb_stored_policy.cpp
          sbb/sbb_training.cpp sbb/selection.cpp sbb/sharing.cpp sbb/team.cpp
          sbb/variation.cpp)
testbed_evolve_part(neat LINKS testbed_evolve_training
  SOURCES neat/crossover.cpp neat/genome.cpp neat/genome_json.cpp neat/mutation.cpp
          neat/neat_learner.cpp neat/neat_stored_policy.cpp neat/neat_training.cpp
          neat/network.cpp neat/params.cpp neat/population.cpp)
testbed_evolve_part(sarsa LINKS testbed_evolve_training
  SOURCES sarsa/linear_sarsa.cpp sarsa/sarsa_learner.cpp sarsa/sarsa_model.cpp
          sarsa/sarsa_stored_policy.cpp sarsa/sarsa_training.cpp)
testbed_evolve_part(cmaes LINKS testbed_evolve_training
  SOURCES cmaes/cmaes.cpp cmaes/cmaes_learner.cpp cmaes/cmaes_stored_policy.cpp
          cmaes/cmaes_training.cpp cmaes/network.cpp)

testbed_evolve_part(arenas
  LINKS testbed_evolve_experiment testbed_evolve_sbb testbed_evolve_sarsa
  SOURCES arenas/acrobot_arena.cpp arenas/acrobot_generalisation.cpp
          arenas/acrobot_training.cpp arenas/doublepole_arena.cpp
          arenas/doublepole_generalisation.cpp arenas/doublepole_training.cpp
          arenas/keepaway_arena.cpp arenas/keepaway_session.cpp arenas/keepaway_training.cpp)

# toml++ parses experiment specs only (configs go through core/config.hpp).
target_link_libraries(testbed_evolve_experiment PRIVATE tomlplusplus::tomlplusplus)
if(MPI_CXX_FOUND)
  target_sources(testbed_evolve_distribution PRIVATE distribution/mpi_cluster.cpp
                                                     distribution/rank_supervisor.cpp)
  target_link_libraries(testbed_evolve_distribution PRIVATE MPI::MPI_CXX)
else()
  target_sources(testbed_evolve_distribution PRIVATE distribution/no_cluster.cpp)
endif()

# The parts, bottom first (tests/CMakeLists.txt checks each one's include path).
set(testbed_evolve_parts play distribution training experiment lgp sbb neat sarsa cmaes arenas)
set(testbed_evolve_parts ${testbed_evolve_parts} PARENT_SCOPE)
add_library(testbed_evolve STATIC)
foreach(part IN LISTS testbed_evolve_parts)
  target_link_libraries(testbed_evolve PUBLIC testbed_evolve_${part})
endforeach()
# What the parts link privately is needed at the final link.
target_link_libraries(testbed_evolve PRIVATE tomlplusplus::tomlplusplus)
if(MPI_CXX_FOUND)
  target_link_libraries(testbed_evolve PRIVATE MPI::MPI_CXX)
endif()
