#pragma once
// The render glue every task with a scene shares, written once: played episodes as
// scenes, a saved trajectory file as one scene, and a live recording for the Python
// environments. A task's file names its types and readers (src/app/tasks/<task>.cpp).
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>

#include "app/live_recording.hpp"
#include "core/error.hpp"
#include "app/task_commands.hpp"

namespace testbed::cli {

// SceneT drawing `trajectory` numbered `episode`, with the settings' view cones if SceneT
// draws any (keepaway); another scene refuses --view-cones.
template <class SceneT, class Trajectory>
std::unique_ptr<SceneT> make_scene(Trajectory&& trajectory, int episode,
                                   const render::RenderSettings& s) {
  if constexpr (std::is_constructible_v<SceneT, Trajectory, int, int, int, std::optional<bool>>) {
    return std::make_unique<SceneT>(std::forward<Trajectory>(trajectory), episode, s.width,
                                    s.height, s.view_cones);
  } else {
    if (s.view_cones)
      throw UsageError("testbed render: --view-cones: only keepaway scenes have view cones");
    return std::make_unique<SceneT>(std::forward<Trajectory>(trajectory), episode, s.width,
                                    s.height);
  }
}

// The request's episodes as scenes: `record(i)` plays episode i and returns its
// trajectory, which SceneT draws numbered i + 1.
template <class SceneT, class Record>
Scenes played_scenes(const RenderRequest& r, Record record) {
  Scenes scenes;
  for (long i = 0; i < r.episodes; ++i)
    scenes.push_back(make_scene<SceneT>(record(static_cast<std::size_t>(i)),
                                        static_cast<int>(i) + 1, r.settings));
  return scenes;
}

// TaskCommands::render_trajectory for a task whose trajectory files `read` parses.
template <class SceneT, auto read>
Scenes trajectory_scene(const Json& doc, const std::string& path,
                        const render::RenderSettings& s) {
  Scenes scenes;
  scenes.push_back(make_scene<SceneT>(read(doc, path), 1, s));
  return scenes;
}

// TaskCommands::record_live: LiveRecordingOf with the task's types (and the function that
// appends the state now, for episodes that record a decision's frame when they leave it).
template <class EpisodeT, class TrajectoryT, class SceneT,
          typename LiveRecordingOf<EpisodeT, TrajectoryT, SceneT>::AppendNow append_now =
              nullptr>
std::unique_ptr<LiveRecording> live_recording(Episode& episode) {
  return std::make_unique<LiveRecordingOf<EpisodeT, TrajectoryT, SceneT>>(episode, append_now);
}

}  // namespace testbed::cli
