# The foundation, below everything else: core (RNG streams, config, files) and the
# trajectory types (plain data and their file formats, no physics engine).
add_subdirectory(core)
add_subdirectory(trajectory)

# The simulations: every task's physics, episodes, baselines and cross-validation.

add_library(testbed_sims
  task_registry.cpp
  acrobot/registration.cpp
  doublepole/registration.cpp
  keepaway/registration.cpp
  acrobot/baselines.cpp
  acrobot/benchmark.cpp
  acrobot/crossval.cpp
  acrobot/crossval_checks.cpp
  acrobot/dynamics.cpp
  acrobot/engine.cpp
  acrobot/episode.cpp
  acrobot/ode_engine.cpp
  acrobot/ode_model.cpp
  acrobot/params.cpp
  acrobot/rk4_engine.cpp
  acrobot/start_states.cpp
  check.cpp
  doublepole/crossval.cpp
  doublepole/dynamics.cpp
  doublepole/engine.cpp
  doublepole/episode.cpp
  doublepole/ode_model.cpp
  doublepole/params.cpp
  keepaway/baselines.cpp
  keepaway/benchmark.cpp
  keepaway/behaviours.cpp
  keepaway/crossval.cpp
  keepaway/episode.cpp
  keepaway/episode_stats.cpp
  keepaway/episode_table.cpp
  keepaway/params.cpp
  keepaway/perception.cpp
  keepaway/rcss_log.cpp
  keepaway/rcss_writer.cpp
  keepaway/referee.cpp
  keepaway/say.cpp
  keepaway/see_crossval.cpp
  keepaway/see_log.cpp
  keepaway/server_params.cpp
  keepaway/skills.cpp
  keepaway/state_vars.cpp
  keepaway/transition_replay.cpp
  keepaway/vision.cpp
  keepaway/world.cpp
  library_versions.cpp
  ode_world.cpp)
testbed_include_root(testbed_sims sims ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(testbed_sims
  PUBLIC testbed_core testbed_trajectory Eigen3::Eigen
  PRIVATE PkgConfig::ODE PkgConfig::LZMA box2d::box2d)
target_compile_definitions(testbed_sims PRIVATE TESTBED_ODE_VERSION="${ODE_VERSION}")
