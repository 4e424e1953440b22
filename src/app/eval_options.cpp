#include "app/eval_options.hpp"

#include "core/names.hpp"

namespace testbed::cli {

void EvalOptions::add_to(ArgParser& parser) {
  parser.option("--episodes", "N", "episodes to play (default 500)", [this](const std::string& v) {
    episodes = parse_integer("--episodes", v, 1, 100000000);
    given.push_back("--episodes");
  });
  parser.option("--seed", "S", "run seed (default 1)", [this](const std::string& v) {
    seed = parse_seed("--seed", v);
    given.push_back("--seed");
  });
  parser.option("--threads", "N", "worker threads (default 1)", [this](const std::string& v) {
    threads = static_cast<int>(parse_integer("--threads", v, 1, 256));
    given.push_back("--threads");
  });
  parser.option("--episodes-out", "FILE",
                "write one JSON line per episode (index, duration, end cause, end state)",
                [this](const std::string& v) {
                  episodes_out = v;
                  given.push_back("--episodes-out");
                });
  parser.option("--record", "FILE", "write one episode's trajectory (JSON, versioned)",
                [this](const std::string& v) {
                  record = v;
                  given.push_back("--record");
                });
  parser.option("--record-episode", "I", "the episode --record writes (default 0, the first)",
                [this](const std::string& v) {
                  record_episode =
                      static_cast<std::size_t>(parse_integer("--record-episode", v, 0, 100000000));
                  given.push_back("--record-episode");
                });
  parser.option("--rcg", "DIR",
                "also write the episodes as rcssserver logs them: DIR/ka.rcg (game log v5) and "
                "DIR/ka.kwy",
                [this](const std::string& v) {
                  rcg = v;
                  given.push_back("--rcg");
                });
  parser.flag("--json", "print one JSON object instead of text", &json);
  parser.flag("--session",
              "keepaway: play the episodes back to back as one rcssserver run does, its "
              "drop-ball rule counting across resets (one thread; default: independent episodes)",
              &session);
}

std::vector<std::string> EvalOptions::ignored(std::span<const std::string_view> honoured) const {
  std::vector<std::string> out;
  for (const std::string& flag : given)
    if (!index_of(honoured, flag)) out.push_back(flag);
  if (json && !index_of(honoured, "--json")) out.push_back("--json");
  if (session && !index_of(honoured, "--session")) out.push_back("--session");
  return out;
}

}  // namespace testbed::cli
