// testbed render: plays episodes with trajectory recording and renders them off-screen to
// PNG frames and, with --video, an MP4; or renders a trajectory saved with --record.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "app/args.hpp"
#include "app/commands.hpp"
#include "app/task_commands.hpp"
#include "app/task_options.hpp"
#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/json_file.hpp"
#include "evolve/play/policy_file.hpp"
#include "render/render.hpp"
#include "sims/task_registry.hpp"

namespace testbed::cli {

namespace {

Scenes trajectory_scenes(const std::string& path, const render::RenderSettings& s) {
  const Json doc = read_json_file(path);
  const Json& name = json_field(doc, "task", path);
  std::string with_files;  // the tasks that write trajectory files, for the message
  for (const TaskCommands* t : task_commands()) {
    if (!t->render_trajectory) continue;
    if (name == t->name) return t->render_trajectory(doc, path, s);
    with_files += (with_files.empty() ? "\"" : ", \"") + std::string(t->name) + "\"";
  }
  json_error(path, "key 'task' must be one of " + with_files);
}

// The task a POLICY is played on: --task, else the policy file's, else the baseline's.
const TaskCommands& task_to_render(std::string& task_name, const PolicyFile* file,
                                   const std::string& policy) {
  if (task_name.empty())
    task_name = file ? file->task : std::string(task_of_baseline(policy)->name);
  const TaskCommands* task = find_task_commands(task_name);
  if (task == nullptr)
    throw UsageError("--task: unknown task '" + task_name + "' (allowed: " + task_names() + ")");
  if (task->render == nullptr)
    throw UsageError("testbed render: the " + task_name + " task has no scene to draw its episodes");
  return *task;
}

// What the command line asks for.
struct RenderArgs {
  TaskOptions task;
  std::string policy_name, task_name, trajectory, out, video;
  std::string play_flag;  // the first flag that only applies to played episodes
  long episodes = 1;
  std::uint64_t seed = 1;
  render::RenderSettings settings;
};

// Parses and checks the command line (nothing is touched yet); nullopt for --help.
std::optional<RenderArgs> parse_render_args(std::span<const std::string> args) {
  RenderArgs a;
  ArgParser parser(
      "testbed render",
      "Plays episodes with trajectory recording and draws them off-screen (OSMesa) into\n"
      "PNG frames OUT/frame_000001.png, ..., and with --video into an MP4 (H.264) through\n"
      "the ffmpeg program. By default one frame per recorded cycle (keepaway, 10 fps) or\n"
      "decision (acrobot, 5 or 20 fps by case), played at real time.\n\n"
      "  testbed render POLICY.json|" +
          baseline_choices() + " --task " + task_choices() +
          "\n"
          "                [--episodes N] [--seed S] [task flags] --out DIR [--video FILE.mp4]\n"
          "                [--size WxH] [--fps F] [--speed X] [--view-cones on|off]\n"
          "  testbed render --trajectory FILE --out DIR [...]");
  const auto playing = [&](const char* flag) {
    if (a.play_flag.empty()) a.play_flag = flag;
  };
  parser.positional("POLICY", "policy file (testbed train) or baseline name", &a.policy_name,
                    false);
  parser.option("--task", task_choices(),
                "task (default: the policy file's, else the first task with the baseline POLICY)",
                [&](const std::string& v) {
                  a.task_name = v;
                  playing("--task");
                });
  parser.option("--trajectory", "FILE", "render a trajectory saved with --record instead",
                [&](const std::string& v) { a.trajectory = v; });
  parser.option("--episodes", "N", "episodes to play and render (default 1)",
                [&](const std::string& v) {
                  a.episodes = parse_integer("--episodes", v, 1, 1000);
                  playing("--episodes");
                });
  parser.option("--seed", "S", "run seed (default 1; keepaway episode i as keepaway eval's)",
                [&](const std::string& v) {
                  a.seed = parse_seed("--seed", v);
                  playing("--seed");
                });
  add_task_flags(parser, a.task);
  parser.option("--out", "DIR", "directory for the PNG frames (created; must hold no frames yet)",
                [&](const std::string& v) { a.out = v; });
  parser.option("--video", "FILE.mp4", "also write an MP4 (needs the ffmpeg program)",
                [&](const std::string& v) { a.video = v; });
  parser.option("--size", "WxH", "frame size, even sides (default 1280x720)",
                [&](const std::string& v) {
                  std::tie(a.settings.width, a.settings.height) = render::parse_size(v);
                });
  parser.option("--fps", "F",
                "output frames per second (default: recorded rate x speed, at most 60)",
                [&](const std::string& v) { a.settings.fps = parse_finite("--fps", v); });
  parser.option("--speed", "X", "playback speed, 1 = real time (default 1)",
                [&](const std::string& v) { a.settings.speed = parse_finite("--speed", v); });
  parser.option("--view-cones", "on|off",
                "keepaway: draw each player's view cone and close range (default: on when "
                "vision is restricted, keepaway.visible_angle under 360)",
                [&](const std::string& v) {
                  if (v != "on" && v != "off")
                    throw UsageError("--view-cones: '" + v + "' is not one of on, off");
                  a.settings.view_cones = v == "on";
                });
  a.task.add_to(parser);
  if (!parser.parse(args)) return std::nullopt;

  if (a.out.empty()) throw UsageError("testbed render: --out DIR is required");
  if (a.trajectory.empty() == a.policy_name.empty()) {
    throw UsageError(
        "testbed render: give a POLICY (file or baseline name) or --trajectory FILE, not both");
  }
  if (!a.trajectory.empty() && (!a.task.empty() || !a.play_flag.empty())) {
    throw UsageError(
        "testbed render: --trajectory renders the file as recorded (one episode); " +
        (a.play_flag.empty() ? std::string("task flags, --config and --set") : a.play_flag) +
        " do not apply");
  }
  a.settings.out_dir = a.out;
  if (!a.video.empty()) {
    check_output_file(a.video, "--video");  // before any frame is drawn
    a.settings.video = a.video;
  }
  render::check_render_settings(a.settings);

  return a;
}

// The POLICY's episodes, played with recording on the task they are rendered on.
Scenes played_scenes(RenderArgs& a) {
  std::optional<PolicyFile> file;
  if (task_of_baseline(a.policy_name) == nullptr) {
    file = read_policy_file(a.policy_name);
    std::fputs(task_version_note(*file, a.policy_name).c_str(), stderr);
  }
  const PolicyFile* policy_file = file ? &*file : nullptr;
  const TaskCommands& t = task_to_render(a.task_name, policy_file, a.policy_name);
  auto keys = file ? training_task_keys(*file, a.policy_name, a.task_name)
                   : std::vector<std::pair<std::string, std::string>>{};
  if (!t.render_limit.empty()) {  // replaces the training value; the command line may too
    const std::string key = std::string(t.render_limit.substr(0, t.render_limit.find('=') + 1));
    std::erase_if(keys, [&](const auto& k) { return k.first.starts_with(key); });
    keys.emplace_back(std::string(t.render_limit), std::string(t.render_limit_why));
  }
  const Config config = a.task.build(keys);
  ConfigReader reader(config);
  return t.render(
      RenderRequest{policy_file, a.policy_name, reader, a.episodes, a.seed, a.settings});
}

// Draws the scenes into the output directory (and video), with a progress line on a
// terminal; returns the exit code.
int draw(const Scenes& scenes, const render::RenderSettings& settings) {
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

}  // namespace

int render_command(std::span<const std::string> args) {
  std::optional<RenderArgs> a = parse_render_args(args);
  if (!a) return 0;
  const Scenes scenes =
      a->trajectory.empty() ? played_scenes(*a) : trajectory_scenes(a->trajectory, a->settings);
  return draw(scenes, a->settings);
}

}  // namespace testbed::cli
