// CMA-ES's registration for training (evolve/training/training_learner.hpp): cmaes.* keys, one
// level, scored by the task's fitness keys as NEAT is; added only through the registries
// (issue 33).
#include "core/config.hpp"
#include "core/error.hpp"
#include "evolve/cmaes/cmaes_learner.hpp"
#include "evolve/training/train_config.hpp"
#include "evolve/training/training_learner.hpp"

namespace testbed::run {

namespace {

void read_config(ConfigReader& c, TrainConfig& t) {
  CmaEsSettings s;
  // Full covariance: n^2 numbers for n weights (three n x n matrices). 32 recurrent units
  // on 4v3 keepaway's 19 inputs are about 1 800 weights, some 80 MB.
  s.hidden = static_cast<int>(c.integer("cmaes.hidden", s.hidden, 0, 32));
  s.recurrent = c.boolean("cmaes.recurrent", s.recurrent);
  if (s.recurrent && s.hidden == 0)
    throw ConfigError("cmaes.recurrent = true needs cmaes.hidden >= 1 (the hidden units recur)");
  s.decoding = c.choice("cmaes.outputs", "argmax", {"argmax", "level"}) == "level"
                   ? cmaes::Decoding::level
                   : cmaes::Decoding::argmax;
  s.sigma0 = c.real("cmaes.sigma0", s.sigma0, 1e-12, 1e6);
  s.init_range = c.real("cmaes.init_range", s.init_range, 0.0, 1e6);
  s.lambda = static_cast<int>(c.integer("cmaes.lambda", s.lambda, 0, 100000));
  if (s.lambda == 1) throw ConfigError("cmaes.lambda must be 0 (Hansen's default) or at least 2");
  s.ipop = c.choice("cmaes.restarts", "ipop", {"ipop", "none"}) == "ipop";
  // lambda doubles at each restart: 12 of them multiply it by 4 096.
  s.max_restarts = static_cast<int>(c.integer("cmaes.max_restarts", s.max_restarts, 0, 12));
  t.learner_settings = s;
}

std::string population(const TrainConfig& t) {
  const CmaEsSettings& s = t.learner_params<CmaEsSettings>();
  return s.lambda > 0 ? std::to_string(s.lambda) + " networks"
                      : "Hansen's default number of networks";
}

}  // namespace

const TrainingLearner kCmaEsLearner{
    .name = "cmaes",
    .id = "cmaes-v1",
    .summary = "CMA-ES on the weights of a fixed network (CMA-NeuroES), IPOP restarts",
    .read_config = read_config,
    .make = construct<CmaEsLearner, CmaEsSettings>,
    .population = population,
    .policy_format = &kCmaEsPolicyFormat};

}  // namespace testbed::run
