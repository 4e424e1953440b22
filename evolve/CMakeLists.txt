add_library(testbed_evolve
  episode_stats.cpp
  evaluate.cpp
  policy_file.cpp
  rollout.cpp
  lgp/program.cpp
  sbb/model.cpp
  sbb/params.cpp
  sbb/policy_model.cpp
  sbb/population_json.cpp
  sbb/profiles.cpp
  sbb/selection.cpp
  sbb/sharing.cpp
  sbb/team.cpp
  sbb/variation.cpp
  run/acrobot_arena.cpp
  run/arena.cpp
  run/game_pool.cpp
  run/keepaway_arena.cpp
  run/progress.cpp
  run/protocol.cpp
  run/run_state.cpp
  run/train_config.cpp
  run/trainer.cpp)
target_include_directories(testbed_evolve PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_evolve PUBLIC testbed_sims)
