#include "app/run_options.hpp"

#include <csignal>

#include "core/error.hpp"

namespace testbed::cli {

namespace {
std::atomic<bool> g_interrupted{false};
extern "C" void on_stop_signal(int) { g_interrupted.store(true); }
}  // namespace

void add_rank_timeout_option(ArgParser& parser, run::Cluster* cluster) {
  parser.option("--rank-timeout", "S",
                "under MPI: stop the job when a rank gets no answer from another for S seconds "
                "(default 600)",
                [cluster](const std::string& v) {
                  const double s = parse_finite("--rank-timeout", v);
                  if (s < 0.1 || s > 1e6)
                    throw UsageError("--rank-timeout: '" + v +
                                     "' must be a number of seconds from 0.1 to 1e6");
                  if (cluster) cluster->set_timeout(s);
                });
}

const std::atomic<bool>* install_stop_signals() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  return &g_interrupted;
}

}  // namespace testbed::cli
