#pragma once
// An episode recorded while it is played, drawn on demand: what the Python environments'
// render_mode="rgb_array" shows. A task's TaskCommands::record_live makes one for its
// episodes (LiveRecordingOf below, with the task's episode, trajectory and scene types).
#include <cstddef>
#include <memory>

#include "render/image.hpp"
#include "render/render.hpp"
#include "sims/task.hpp"

namespace testbed::cli {

class LiveRecording {
 public:
  virtual ~LiveRecording() = default;
  // The latest recorded frame (the state the episode shows now), width x height RGBA.
  virtual render::Image latest_frame(int width, int height) const = 0;
  // Recorded frames per simulated second.
  virtual double frame_rate() const = 0;
};

// Records into a TrajectoryT through EpisodeT::record_to; draws with SceneT. Episodes that
// record a decision's frame only when they leave it (the acrobot's, the double pole's)
// name a function that appends the state now to a copy of the trajectory.
template <class EpisodeT, class TrajectoryT, class SceneT>
class LiveRecordingOf final : public LiveRecording {
 public:
  // `episode` must be an EpisodeT; it records into this object until it is destroyed.
  using AppendNow = void (*)(const EpisodeT& episode, TrajectoryT& trajectory);
  explicit LiveRecordingOf(Episode& episode, AppendNow append_now = nullptr)
      : episode_(dynamic_cast<EpisodeT&>(episode)), append_now_(append_now) {
    episode_.record_to(&trajectory_);
  }
  ~LiveRecordingOf() override { episode_.record_to(nullptr); }
  render::Image latest_frame(int width, int height) const override {
    TrajectoryT now = trajectory_;
    if (append_now_ != nullptr && !episode_.done()) append_now_(episode_, now);
    now.policy = "from Python";  // the HUD's policy label
    const SceneT scene(std::move(now), 1, width, height);
    const std::size_t frames = scene.frames();
    return render::render_frame(scene, frames == 0 ? 0 : frames - 1, width, height);
  }
  // Valid once the episode has been reset (the trajectory then holds its timing).
  double frame_rate() const override { return SceneT(trajectory_, 1, 64, 64).frame_rate(); }

 private:
  EpisodeT& episode_;
  AppendNow append_now_;
  TrajectoryT trajectory_;
};

}  // namespace testbed::cli
