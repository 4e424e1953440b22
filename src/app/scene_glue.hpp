#pragma once
// The render glue every task with a scene shares, written once: played episodes as
// scenes, a saved trajectory file as one scene, and a live recording for the Python
// environments. A task's file names its types and readers (src/app/tasks/<task>.cpp).
#include <cstddef>
#include <memory>
#include <string>

#include "app/live_recording.hpp"
#include "app/task_commands.hpp"

namespace testbed::cli {

// The request's episodes as scenes: `record(i)` plays episode i and returns its
// trajectory, which SceneT draws numbered i + 1.
template <class SceneT, class Record>
Scenes played_scenes(const RenderRequest& r, Record record) {
  Scenes scenes;
  for (long i = 0; i < r.episodes; ++i) {
    scenes.push_back(std::make_unique<SceneT>(record(static_cast<std::size_t>(i)),
                                              static_cast<int>(i) + 1, r.settings.width,
                                              r.settings.height));
  }
  return scenes;
}

// TaskCommands::render_trajectory for a task whose trajectory files `read` parses.
template <class SceneT, auto read>
Scenes trajectory_scene(const Json& doc, const std::string& path,
                        const render::RenderSettings& s) {
  Scenes scenes;
  scenes.push_back(std::make_unique<SceneT>(read(doc, path), 1, s.width, s.height));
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
