#include "evolve/cmaes/cmaes_learner.hpp"

#include <limits>
#include <stdexcept>

#include "evolve/cmaes/cmaes_stored_policy.hpp"
#include "evolve/play/policy_file.hpp"

namespace testbed::run {

namespace {

class Networks final : public Contestants {
 public:
  Networks(const std::vector<Id>& ids, const std::vector<cmaes::Network>& nets)
      : ids_(ids), nets_(nets) {}
  std::size_t size() const override { return nets_.size(); }
  std::uint64_t id(std::size_t i) const override { return ids_[i]; }
  std::unique_ptr<Policy> policy(std::size_t i, std::vector<std::uint64_t>*) const override {
    return std::make_unique<cmaes::NetworkPolicy>(nets_[i],
                                                  "cmaes network " + std::to_string(ids_[i]));
  }

 private:
  const std::vector<Id>& ids_;
  const std::vector<cmaes::Network>& nets_;
};

}  // namespace

CmaEsLearner::CmaEsLearner(const CmaEsSettings& settings, const Task& task, std::uint64_t seed)
    : settings_(settings),
      task_(task),
      seed_(seed),
      shape_(cmaes::shape_for(task.observation_size(), task.num_actions(), settings.hidden,
                              settings.recurrent, settings.decoding)) {}

cmaes::CmaEs CmaEsLearner::fresh(int restart) const {
  // Generation 0 of the breeding stream is never a generation's; a restart adds its number.
  Rng rng = Rng::stream(seed_, {kBreedStream, 0, 0, static_cast<std::uint64_t>(restart)});
  Eigen::VectorXd mean(shape_.weights());
  for (Eigen::Index i = 0; i < mean.size(); ++i)
    mean[i] = settings_.init_range > 0 ? rng.uniform(-settings_.init_range, settings_.init_range)
                                       : 0.0;
  const int base = cmaes::Strategy::defaults(shape_.weights(), settings_.lambda).lambda;
  return cmaes::CmaEs(std::move(mean), settings_.sigma0, base << restart);
}

void CmaEsLearner::start() { es_ = fresh(0); }

Json CmaEsLearner::generation(GenerationContext& ctx) {
  Rng rng = ctx.stream(kBreedStream);
  const std::vector<Eigen::VectorXd>& points = es_->ask(rng);
  networks_.clear();
  ids_.clear();
  for (const Eigen::VectorXd& x : points) {
    networks_.push_back(cmaes::Network{shape_, std::vector<double>(x.data(), x.data() + x.size())});
    ids_.push_back(next_id_++);
  }
  const Networks contestants(ids_, networks_);
  const Evaluation& e = ctx.evaluate(contestants);
  std::vector<double> values;  // CMA-ES minimises
  for (Id id : ids_) values.push_back(-e.selection.at(id));
  es_->tell(values);
  const cmaes::Strategy& s = es_->strategy();
  const Eigen::VectorXd& d = es_->mean();  // for the log: where the search stands
  Json fields{{"lambda", s.lambda},
              {"sigma", es_->sigma()},
              {"restarts", restarts_},
              {"mean_norm", d.norm()}};
  if (const std::optional<std::string> why = es_->stop_reason()) {
    fields["stopped"] = *why;
    if (settings_.ipop && restarts_ < settings_.max_restarts)
      es_ = fresh(++restarts_);
    else
      ctx.finish_run();
  }
  ctx.report(contestants);
  ctx.forget(ids_);
  return fields;
}

void CmaEsLearner::save_policy(Id id, const std::filesystem::path& file,
                               const Json& training) const {
  for (std::size_t i = 0; i < ids_.size(); ++i)
    if (ids_[i] == id)
      return write_policy_file(file, *cmaes::stored_policy(borrowed(networks_[i])), task_.name(),
                               task_.observation_size(), task_.num_actions(), training);
  throw std::logic_error("CmaEsLearner::save_policy: no network " + std::to_string(id));
}

Json CmaEsLearner::save() const {
  return Json{{"strategy", es_->to_json()}, {"restarts", restarts_}, {"next_id", next_id_}};
}

void CmaEsLearner::load(const Json& state, std::string_view source) {
  const std::string src(source);
  es_ = cmaes::CmaEs::from_json(json_field(state, "strategy", src, "learner: "), src);
  if (es_->mean().size() != shape_.weights())
    json_error(src, "learner: the strategy searches " + std::to_string(es_->mean().size()) +
                        " weights, this run's network has " + std::to_string(shape_.weights()));
  restarts_ = static_cast<int>(
      json_integer_field(state, "restarts", src, "learner: ", 0, settings_.max_restarts));
  next_id_ = static_cast<Id>(json_integer_field(state, "next_id", src, "learner: ", 1,
                                                std::numeric_limits<long>::max()));
}

}  // namespace testbed::run
