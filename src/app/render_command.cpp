// testbed render: plays episodes with trajectory recording and renders them off-screen to
// PNG frames and, with --video, an MP4; or renders a trajectory saved with --record.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "app/args.hpp"
#include "app/commands.hpp"
#include "app/keepaway_eval.hpp"
#include "app/task_options.hpp"
#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/json_file.hpp"
#include "evolve/baseline_policies.hpp"
#include "evolve/policy_file.hpp"
#include "evolve/rollout.hpp"
#include "render/acrobot_scene.hpp"
#include "render/doublepole_scene.hpp"
#include "render/keepaway_scene.hpp"
#include "render/render.hpp"
#include "sims/acrobot/baselines.hpp"
#include "sims/acrobot/episode.hpp"
#include "sims/acrobot/start_states.hpp"
#include "sims/doublepole/episode.hpp"
#include "sims/keepaway/baselines.hpp"
#include "sims/keepaway/episode.hpp"
#include "sims/task_registry.hpp"

namespace testbed::cli {

namespace {

using Scenes = std::vector<std::unique_ptr<render::Scene>>;

// Episode i as `keepaway eval` plays it.
Scenes keepaway_scenes(const keepaway::Params& params, const std::string& label,
                       const EpisodePolicyFactory& make_policy, long episodes, std::uint64_t seed,
                       const render::RenderSettings& s) {
  Scenes scenes;
  for (long i = 0; i < episodes; ++i) {
    scenes.push_back(std::make_unique<render::KeepawayScene>(
        record_keepaway_episode(params, make_policy, seed, static_cast<std::size_t>(i), label),
        static_cast<int>(i) + 1, s.width, s.height));
  }
  return scenes;
}

// Episode 0 starts hanging (policy stream (seed, 0), as `acrobot run`), episode i > 0 from
// the (i-1)-th generalisation start of seed 001, policy stream (seed, 2i).
Scenes acrobot_scenes(const acrobot::Params& params, const std::string& label,
                      const EpisodePolicyFactory& make_policy, long episodes, std::uint64_t seed,
                      const render::RenderSettings& s) {
  const std::vector<acrobot::State> starts = acrobot::generalisation_starts();
  if (episodes > static_cast<long>(starts.size()) + 1) {
    throw UsageError("--episodes: the acrobot has " + std::to_string(starts.size() + 1) +
                     " start states to render (hanging, then the generalisation starts)");
  }
  Scenes scenes;
  for (long i = 0; i < episodes; ++i) {
    const auto index = static_cast<std::size_t>(i);
    const acrobot::State start = i == 0 ? acrobot::hanging() : starts[index - 1];
    acrobot::AcrobotEpisode episode(params);
    acrobot::AcrobotTrajectory t;
    episode.record_to(&t);
    const std::unique_ptr<Policy> policy = make_policy(index);
    const auto start_array = start.as_array();
    rollout(episode, *policy, start_array, Rng::stream(seed, {2 * index + 1}));
    t.policy = label;
    scenes.push_back(std::make_unique<render::AcrobotScene>(std::move(t), static_cast<int>(i) + 1,
                                                            s.width, s.height));
  }
  return scenes;
}

// Episode 0 from the benchmark's start, episode i > 0 from the (i-1)-th generalisation
// start (as `testbed eval` tests them).
Scenes doublepole_scenes(const doublepole::Params& params, const std::string& label,
                         const EpisodePolicyFactory& make_policy, long episodes,
                         const render::RenderSettings& s) {
  const std::vector<std::vector<double>> starts = doublepole::generalisation_starts();
  if (episodes > static_cast<long>(starts.size()) + 1)
    throw UsageError("--episodes: the double pole has " + std::to_string(starts.size() + 1) +
                     " start states to render (the benchmark's, then the generalisation starts)");
  Scenes scenes;
  for (long i = 0; i < episodes; ++i) {
    const auto index = static_cast<std::size_t>(i);
    doublepole::DoublePoleEpisode episode(params);
    doublepole::DoublePoleTrajectory t;
    episode.record_to(&t);
    const std::unique_ptr<Policy> policy = make_policy(index);
    rollout(episode, *policy, i == 0 ? std::span<const double>{} : starts[index - 1], Rng(0));
    t.policy = label;
    scenes.push_back(std::make_unique<render::DoublePoleScene>(
        std::move(t), static_cast<int>(i) + 1, s.width, s.height));
  }
  return scenes;
}

Scenes trajectory_scenes(const std::string& path, const render::RenderSettings& s) {
  const Json doc = read_json_file(path);
  const Json& task = json_field(doc, "task", path);
  Scenes scenes;
  if (task == "keepaway") {
    scenes.push_back(std::make_unique<render::KeepawayScene>(
        keepaway::keepaway_trajectory_from_json(doc, path), 1, s.width, s.height));
  } else if (task == "acrobot") {
    scenes.push_back(std::make_unique<render::AcrobotScene>(
        acrobot::acrobot_trajectory_from_json(doc, path), 1, s.width, s.height));
  } else {
    json_error(path, "key 'task' must be \"keepaway\" or \"acrobot\"");
  }
  return scenes;
}

}  // namespace

int render_command(std::span<const std::string> args) {
  ArgParser parser(
      "testbed render",
      "Plays episodes with trajectory recording and draws them off-screen (OSMesa) into\n"
      "PNG frames OUT/frame_000001.png, ..., and with --video into an MP4 (H.264) through\n"
      "the ffmpeg program. By default one frame per recorded cycle (keepaway, 10 fps) or\n"
      "decision (acrobot, 5 or 20 fps by case), played at real time.\n\n"
      "  testbed render POLICY.json|hand-coded|always-hold|random|pump|zero --task "
      "keepaway|acrobot|doublepole\n"
      "                [--episodes N] [--seed S] [task flags] --out DIR [--video FILE.mp4]\n"
      "                [--size WxH] [--fps F] [--speed X]\n"
      "  testbed render --trajectory FILE --out DIR [...]");
  TaskOptions task;
  std::string policy_name, task_name, trajectory, out, video;
  std::string play_flag;  // the first flag that only applies to played episodes
  const auto playing = [&](const char* flag) {
    if (play_flag.empty()) play_flag = flag;
  };
  parser.positional("POLICY", "policy file (testbed train) or baseline name", &policy_name, false);
  parser.option("--task", "keepaway|acrobot|doublepole",
                "task (default: the policy file's, acrobot for pump|zero, else keepaway)",
                [&](const std::string& v) {
                  task_name = v;
                  playing("--task");
                });
  parser.option("--trajectory", "FILE", "render a trajectory saved with --record instead",
                [&](const std::string& v) { trajectory = v; });
  long episodes = 1;
  parser.option("--episodes", "N", "episodes to play and render (default 1)",
                [&](const std::string& v) {
                  episodes = parse_integer("--episodes", v, 1, 1000);
                  playing("--episodes");
                });
  std::uint64_t seed = 1;
  parser.option("--seed", "S", "run seed (default 1; keepaway episode i as keepaway eval's)",
                [&](const std::string& v) {
                  seed = parse_seed("--seed", v);
                  playing("--seed");
                });
  task.alias(parser, "--field", {"keepaway.length", "keepaway.width"}, "M",
             "keepaway: square region side, 5 to 100 m (default 20)");
  task.alias(parser, "--keepers", {"keepaway.keepers"}, "K", "keepaway: keepers (default 3)");
  task.alias(parser, "--takers", {"keepaway.takers"}, "T", "keepaway: takers (default 2)");
  task.alias(parser, "--profile", {"keepaway.profile"}, "v19|v15|classic",
             "keepaway: server profile");
  task.alias(parser, "--noise", {"keepaway.noise"}, "on|off", "keepaway: all noise sources");
  task.alias(parser, "--engine", {"acrobot.engine"}, "ode|rk4", "acrobot: physics engine");
  task.alias(parser, "--case", {"acrobot.case"}, "1|2", "acrobot: update case");
  parser.option("--out", "DIR", "directory for the PNG frames (created; must hold no frames yet)",
                [&](const std::string& v) { out = v; });
  parser.option("--video", "FILE.mp4", "also write an MP4 (needs the ffmpeg program)",
                [&](const std::string& v) { video = v; });
  render::RenderSettings settings;
  parser.option("--size", "WxH", "frame size, even sides (default 1280x720)",
                [&](const std::string& v) {
                  std::tie(settings.width, settings.height) = render::parse_size(v);
                });
  parser.option("--fps", "F",
                "output frames per second (default: recorded rate x speed, at most 60)",
                [&](const std::string& v) { settings.fps = parse_finite("--fps", v); });
  parser.option("--speed", "X", "playback speed, 1 = real time (default 1)",
                [&](const std::string& v) { settings.speed = parse_finite("--speed", v); });
  task.add_to(parser);
  if (!parser.parse(args)) return 0;

  if (out.empty()) throw UsageError("testbed render: --out DIR is required");
  if (trajectory.empty() == policy_name.empty()) {
    throw UsageError(
        "testbed render: give a POLICY (file or baseline name) or --trajectory FILE, not both");
  }
  if (!trajectory.empty() && (!task.empty() || !play_flag.empty())) {
    throw UsageError(
        "testbed render: --trajectory renders the file as recorded (one episode); " +
        (play_flag.empty() ? std::string("task flags, --config and --set") : play_flag) +
        " do not apply");
  }
  settings.out_dir = out;
  if (!video.empty()) {
    check_output_file(video, "--video");  // before any frame is drawn
    settings.video = video;
  }
  render::check_render_settings(settings);

  Scenes scenes;
  if (!trajectory.empty()) {
    scenes = trajectory_scenes(trajectory, settings);
  } else {
    const bool baseline =
        keepaway::find_baseline(policy_name) || acrobot::find_baseline(policy_name);
    std::optional<PolicyFile> file;
    if (!baseline) {
      file = read_policy_file(policy_name);
      std::fputs(task_version_note(*file, policy_name).c_str(), stderr);
    }
    if (task_name.empty()) {
      task_name = file                                               ? file->task
                  : (policy_name == "pump" || policy_name == "zero") ? "acrobot"
                                                                     : "keepaway";
    }
    if (find_task(task_name) == nullptr)
      throw UsageError("--task: unknown task '" + task_name + "' (allowed: " + task_names() + ")");
    auto keys = file ? training_task_keys(*file, policy_name, task_name)
                     : std::vector<std::pair<std::string, std::string>>{};
    // A balancing double pole would record 100 000 decisions: 30 s by default (--set
    // doublepole.max_decisions=N for more).
    if (task_name == "doublepole") {
      std::erase_if(keys,
                    [](const auto& k) { return k.first.starts_with("doublepole.max_decisions="); });
      keys.emplace_back("doublepole.max_decisions=1500", "testbed render (30 s by default)");
    }
    const Config config = task.build(keys);
    ConfigReader reader(config);
    if (task_name == "keepaway") {
      const keepaway::Params params = keepaway::read_params(reader);
      reader.finish();
      EpisodePolicyFactory make;
      if (file) {
        check_policy_fits(*file, policy_name, "keepaway", params.num_state_vars(), params.keepers);
        make = [&](std::size_t) { return file->make_policy(); };
      } else {
        const keepaway::Baseline b =
            keepaway::parse_baseline(policy_name, "POLICY for --task keepaway");
        make = keepaway_baseline_factory(b, params, seed);
      }
      scenes = keepaway_scenes(params, policy_name, make, episodes, seed, settings);
    } else if (task_name == "doublepole") {
      const doublepole::Params params = doublepole::read_params(reader);
      reader.finish();
      if (!file)
        throw UsageError(
            "testbed render --task doublepole: POLICY must be a policy file (the "
            "double pole has no baseline policies)");
      check_policy_fits(*file, policy_name, "doublepole", params.velocities ? 6 : 3,
                        params.force_levels);
      scenes = doublepole_scenes(
          params, policy_name, [&](std::size_t) { return file->make_policy(); }, episodes,
          settings);
    } else {
      const acrobot::Params params = acrobot::read_params(reader);
      reader.finish();
      EpisodePolicyFactory make;
      if (file) {
        check_policy_fits(*file, policy_name, "acrobot", 4, acrobot::kNumActions);
        make = [&](std::size_t) { return file->make_policy(); };
      } else {
        const acrobot::Baseline b =
            acrobot::parse_baseline(policy_name, "POLICY for --task acrobot");
        make = [&, b](std::size_t i) -> std::unique_ptr<Policy> {
          return std::make_unique<AcrobotBaselinePolicy>(b, Rng::stream(seed, {2 * i}));
        };
      }
      scenes = acrobot_scenes(params, policy_name, make, episodes, seed, settings);
    }
  }
  // Only now, with everything valid, touch the output directory.
  render::check_frame_budget(scenes, settings);
  render::prepare_output_dir(settings.out_dir);
  const bool terminal = isatty(fileno(stdout));
  const render::RenderResult r =
      render::render_scenes(scenes, settings, [&](std::size_t done, std::size_t total) {
        if (terminal && (done % 25 == 0 || done == total)) {
          std::printf("\rrendering frame %zu / %zu", done, total);
          std::fflush(stdout);
        }
      });
  if (terminal) std::printf("\n");
  std::printf("render: %zu frames (%dx%d, %g fps, speed %g) written to %s/frame_*.png\n", r.frames,
              settings.width, settings.height, r.fps, settings.speed, settings.out_dir.c_str());
  if (r.video_error) {
    std::fprintf(stderr, "testbed: error: %s\n", r.video_error->c_str());
    return 1;
  }
  if (settings.video) std::printf("video written to %s\n", settings.video->c_str());
  return 0;
}

}  // namespace testbed::cli
