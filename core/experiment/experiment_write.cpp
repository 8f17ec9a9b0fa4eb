// ExperimentToJson: every field written out, in the order experiment.h documents, so that the
// file is a complete record of the run and ParseExperiment reads the same experiment back.
#include "experiment/experiment.h"
#include "experiment/experiment_defaults.h"
#include "experiment/json_document.h"
#include "experiment/json_fields.h"

namespace bps {

namespace {

using internal::Json;
using internal::MatrixToJson;
using internal::VectorToJson;

Json PlantToJson(const PlantSpec& plant) {
  Json json = {{"type", plant.type}};
  if (plant.type == "cart_pole") {
    for (const internal::CartPoleField& field : internal::CartPoleFields()) {
      json[field.key] = plant.cart_pole.*field.member;
    }
  } else if (plant.type == "pantograph") {
    for (const internal::PantographField& field : internal::PantographFields()) {
      json[field.key] = field.Of(plant.pantograph);
    }
    json["control_law"] = internal::ControlLawName(plant.pantograph.control_law);
  } else if (plant.type == "linear_gaussian") {
    const LinearGaussianParameters& p = plant.linear_gaussian;
    json["A"] = MatrixToJson(p.A);
    json["B"] = MatrixToJson(p.B);
    json["W"] = MatrixToJson(p.W);
    json["m0"] = VectorToJson(p.m0);
    json["S0"] = MatrixToJson(p.S0);
    json["dt"] = p.dt;
  }
  return json;
}

Json BoxToJson(const std::vector<BoxBoundSpec>& box) {
  Json json = Json::object();
  for (const BoxBoundSpec& bound : box) json[bound.state] = {bound.lower, bound.upper};
  return json;
}

Json RewardToJson(const RewardSpec& reward) {
  Json json = {{"type", reward.type}};
  if (reward.type == "interval") {
    json["box"] = BoxToJson(reward.box);
    json["outside"] = reward.outside;
    return json;
  }
  if (reward.type == "absolute") {
    json["state_weights"] = reward.state_weights;
    json["action_weights"] = reward.action_weights;
    json["box"] = BoxToJson(reward.box);
  } else {
    json["Q"] = MatrixToJson(reward.Q);
    json["C"] = MatrixToJson(reward.C);
    if (reward.type == "bounded_quadratic") json["box"] = BoxToJson(reward.box);
  }
  json["failure"] = reward.failure;
  return json;
}

Json PolicyToJson(const PolicySpec& policy) {
  Json json = {{"type", policy.type}, {"sigma", policy.sigma}};
  if (policy.type == "fuzzy_pd") {
    json["error_state"] = policy.error_state;
    json["rate_state"] = policy.rate_state;
    json["error_universe"] = policy.error_universe;
    json["rate_universe"] = policy.rate_universe;
    json["consequent"] = policy.consequent;
  }
  return json;
}

Json AlgorithmToJson(const AlgorithmSpec& algorithm) {
  Json json = {{"type", algorithm.type}};
  if (algorithm.is_adaptive_pd()) {
    const AdaptivePdOptions& options = algorithm.adaptive_pd;
    json["iterations"] = options.max_iterations;
    json["eta"] = options.eta;
    json["error_unit"] = options.error_unit;
    json["epsilon"] = options.epsilon;
    json["delta"] = options.delta;
    json["gain_floor"] = options.gain_floor;
    json["initial_theta"] = VectorToJson(options.initial_theta);
    return json;
  }
  if (algorithm.is_gradient()) {
    // Only the active step rule's number: the file must give exactly one of them.
    const PolicyGradientOptions& options = algorithm.gradient;
    json["iterations"] = options.iterations;
    json["episodes"] = options.episodes;
    if (options.step_rule == StepRule::kFixed) {
      json["learning_rate"] = options.learning_rate;
    } else {
      json["eps"] = options.eps;
    }
    json["baseline"] = BaselineName(options.baseline);
    json["initial_theta"] = VectorToJson(options.initial_theta);
    return json;
  }
  const MetropolisHastingsOptions& mh = algorithm.mh;
  json["iterations"] = mh.iterations;
  json["particles"] = algorithm.filter.particles;
  json["resampling"] = ResamplingName(algorithm.filter.resampling);
  json["ess_threshold"] = algorithm.filter.ess_threshold;
  json["proposal_cov"] = MatrixToJson(mh.proposal_cov);
  json["prior_mean"] = VectorToJson(mh.prior_mean);
  json["prior_cov"] = MatrixToJson(mh.prior_cov);
  json["initial_theta"] = VectorToJson(mh.initial_theta);
  return json;
}

// Only the keys given: "value" or "note", never both.
Json ReferenceToJson(const ReferenceFigure& reference) {
  Json json = {{"figure", reference.figure}};
  if (reference.value) json["value"] = *reference.value;
  if (!reference.note.empty()) json["note"] = reference.note;
  json["unit"] = reference.unit;
  json["source"] = reference.source;
  return json;
}

}  // namespace

std::string ExperimentToJson(const Experiment& experiment) {
  Json json = Json::object();
  json["name"] = experiment.name;
  json["description"] = experiment.description;
  json["groups"] = experiment.groups;
  if (experiment.reference) json["reference"] = ReferenceToJson(*experiment.reference);
  json["plant"] = PlantToJson(experiment.plant);
  json["policy"] = PolicyToJson(experiment.policy);
  json["reward"] = RewardToJson(experiment.reward);
  json["horizon"] = experiment.horizon;
  json["gamma"] = experiment.gamma;
  json["kappa"] = experiment.kappa;
  json["seed"] = experiment.seed;
  json["algorithm"] = AlgorithmToJson(experiment.algorithm);
  return internal::PrettyPrint(json);
}

}  // namespace bps
