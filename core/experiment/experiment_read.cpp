// ParseExperiment and LoadExperimentFile: JSON to an Experiment with the defaults filled in,
// then ValidateExperiment. Reading checks JSON types and unknown keys; ranges, sizes and
// definiteness are the validator's, so that experiments built in code get the same checks.
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "experiment/experiment.h"
#include "experiment/experiment_defaults.h"
#include "experiment/experiment_factory.h"
#include "experiment/experiment_reward_reader.h"
#include "experiment/json_document.h"
#include "experiment/json_fields.h"

namespace bps {

namespace {

using internal::Json;
using internal::ObjectFields;
using internal::ReadInt;
using internal::ReadMatrix;
using internal::ReadNumber;
using internal::ReadString;
using internal::ReadVector;

// An experiment file is a few kilobytes; this only stops `bps run /dev/zero` from eating memory.
constexpr std::size_t kMaxFileBytes = 16u << 20;

const Json& EmptyObject() {
  static const Json empty = Json::object();
  return empty;
}

// The object at `key`, or {} when absent (every field inside then takes its default).
const Json& ObjectOrEmpty(const ObjectFields& fields, const std::string& key) {
  const Json* value = fields.Find(key);
  return value == nullptr ? EmptyObject() : *value;
}

std::string ReadType(const ObjectFields& fields, const std::string& fallback,
                     const std::vector<std::string>& known, const std::string& what) {
  const Json* value = fields.Find("type");
  const std::string path = fields.PathOf("type");
  const std::string type = value == nullptr ? fallback : ReadString(*value, path);
  internal::CheckKnownType(type, known, what, path);
  return type;
}

PlantSpec ReadPlant(const Json& json) {
  const ObjectFields fields(json, "plant");
  std::string known;
  for (const std::string& name : internal::kPlantTypes) known += (known.empty() ? "" : ", ") + name;
  const std::string path = fields.PathOf("type");
  PlantSpec spec;
  spec.type = ReadString(fields.Require("type", "required (known: " + known + ")"), path);
  internal::CheckKnownType(spec.type, internal::kPlantTypes, "plant type", path);
  if (spec.type == "cart_pole") {
    std::vector<std::string> keys = {"type"};
    for (const internal::CartPoleField& field : internal::CartPoleFields()) {
      keys.push_back(field.key);
    }
    fields.RejectUnknownKeys(keys);
    for (const internal::CartPoleField& field : internal::CartPoleFields()) {
      if (const Json* value = fields.Find(field.key)) {
        spec.cart_pole.*field.member = ReadNumber(*value, fields.PathOf(field.key));
      }
    }
    return spec;
  }
  if (spec.type == "pantograph") {
    std::vector<std::string> keys = {"type", "control_law"};
    for (const internal::PantographField& field : internal::PantographFields()) {
      keys.push_back(field.key);
    }
    fields.RejectUnknownKeys(keys);
    for (const internal::PantographField& field : internal::PantographFields()) {
      if (const Json* value = fields.Find(field.key)) {
        field.Of(spec.pantograph) = ReadNumber(*value, fields.PathOf(field.key));
      }
    }
    if (const Json* value = fields.Find("control_law")) {
      const std::string law = ReadString(*value, fields.PathOf("control_law"));
      internal::CheckKnownType(law, internal::kControlLawNames, "control law",
                               fields.PathOf("control_law"));
      spec.pantograph.control_law = law == "plain_pd" ? PantographControlLaw::kPlainPd
                                                      : PantographControlLaw::kComputedTorque;
    }
    return spec;
  }
  fields.RejectUnknownKeys({"type", "A", "B", "W", "m0", "S0", "dt"});
  const std::string required = "required for a linear_gaussian plant";
  LinearGaussianParameters& p = spec.linear_gaussian;
  p.A = ReadMatrix(fields.Require("A", required), fields.PathOf("A"));
  p.B = ReadMatrix(fields.Require("B", required), fields.PathOf("B"));
  p.W = ReadMatrix(fields.Require("W", required), fields.PathOf("W"));
  p.m0 = ReadVector(fields.Require("m0", required), fields.PathOf("m0"));
  p.S0 = ReadMatrix(fields.Require("S0", required), fields.PathOf("S0"));
  if (const Json* value = fields.Find("dt")) p.dt = ReadNumber(*value, fields.PathOf("dt"));
  return spec;
}

PolicySpec ReadPolicy(const Json& json) {
  const ObjectFields fields(json, "policy");
  PolicySpec spec;
  spec.type = ReadType(fields, spec.type, internal::kPolicyTypes, "policy type");
  const bool fuzzy = spec.type == "fuzzy_pd";
  fields.RejectUnknownKeys(fuzzy                             ? internal::kFuzzyPolicyKeys
                           : spec.type == "task_space_pd" ? internal::kTaskSpacePdPolicyKeys
                                                             : internal::kLinearPolicyKeys,
                           "for type '" + spec.type + "'");
  // Each reads the key if present and otherwise keeps `target` (its default).
  const auto read = [&fields](const char* key, auto& target, auto reader) {
    if (const Json* value = fields.Find(key)) target = reader(*value, fields.PathOf(key));
  };
  read("sigma", spec.sigma, ReadNumber);
  if (fuzzy) {
    read("error_state", spec.error_state, ReadString);
    read("rate_state", spec.rate_state, ReadString);
    read("error_universe", spec.error_universe, ReadNumber);
    read("rate_universe", spec.rate_universe, ReadNumber);
    read("consequent", spec.consequent, ReadNumber);
  }
  return spec;
}

// The PMMH options; for a gradient experiment (`active` false) the same defaults, unread, so
// that switching the type in code gives a usable experiment where the plant has defaults.
void ReadPmmh(const ObjectFields& fields, bool active, const PlantSpec& plant,
              const PolicySpec& policy, AlgorithmSpec& spec) {
  const auto read = [&fields, active](const char* key, auto& target, auto reader) {
    if (!active) return;
    if (const Json* value = fields.Find(key)) target = reader(*value, fields.PathOf(key));
  };
  MetropolisHastingsOptions& mh = spec.mh;
  ParticleFilterOptions& filter = spec.filter;
  mh.iterations = internal::kDefaultIterations;
  read("iterations", mh.iterations, ReadInt);
  filter.particles = internal::kDefaultParticles;
  read("particles", filter.particles, ReadInt);
  std::string resampling = ResamplingName(filter.resampling);
  read("resampling", resampling, ReadString);
  internal::CheckKnownType(resampling, internal::kResamplingNames, "resampling scheme",
                           fields.PathOf("resampling"));
  filter.resampling = *ParseResampling(resampling);
  read("ess_threshold", filter.ess_threshold, ReadNumber);

  const int d = internal::ParameterDim(plant, policy);
  if (plant.type == "cart_pole") {
    mh.proposal_cov = policy.type == "fuzzy_pd" ? internal::FuzzyProposalCov()
                                                : internal::CartPoleProposalCov();
  } else if (active && fields.Find("proposal_cov") == nullptr) {
    fields.Require("proposal_cov", "required for a " + plant.type + " plant (no default)");
  }
  read("proposal_cov", mh.proposal_cov, ReadMatrix);
  mh.prior_mean = Eigen::VectorXd::Zero(d);
  read("prior_mean", mh.prior_mean, ReadVector);
  mh.prior_cov = internal::kDefaultPriorVariance * Eigen::MatrixXd::Identity(d, d);
  read("prior_cov", mh.prior_cov, ReadMatrix);
  mh.initial_theta = Eigen::VectorXd::Zero(d);
  read("initial_theta", mh.initial_theta, ReadVector);
}

// The policy-gradient options; for a PMMH experiment (`active` false) their defaults, unread.
void ReadGradient(const ObjectFields& fields, bool active, const std::string& type, int d,
                  PolicyGradientOptions& options) {
  const auto read = [&fields, active](const char* key, auto& target, auto reader) {
    if (!active) return;
    if (const Json* value = fields.Find(key)) target = reader(*value, fields.PathOf(key));
  };
  options.method = ParseGradientMethod(type).value_or(GradientMethod::kEnac);
  options.iterations = internal::kDefaultGradientIterations;
  read("iterations", options.iterations, ReadInt);
  options.episodes = internal::kDefaultEpisodes;
  read("episodes", options.episodes, ReadInt);
  const bool fixed = active && fields.Find("learning_rate") != nullptr;
  if (fixed && fields.Find("eps") != nullptr) {
    throw ExperimentError(fields.path(),
                          "learning_rate (a fixed step alpha) and eps (the normalised step "
                          "alpha = sqrt(eps / g^T g)) are both given; give one of them");
  }
  options.step_rule = fixed ? StepRule::kFixed : StepRule::kNormalised;
  options.learning_rate = PolicyGradientOptions{}.learning_rate;
  read("learning_rate", options.learning_rate, ReadNumber);
  options.eps = internal::kDefaultEps;
  read("eps", options.eps, ReadNumber);
  std::string baseline = BaselineName(Baseline::kOptimal);
  read("baseline", baseline, ReadString);
  internal::CheckKnownType(baseline, internal::kBaselineNames, "baseline",
                           fields.PathOf("baseline"));
  options.baseline = *ParseBaseline(baseline);
  options.initial_theta = Eigen::VectorXd::Zero(d);
  read("initial_theta", options.initial_theta, ReadVector);
}

// The adaptive-PD options (Alg. 9); for other algorithms their defaults, unread.
void ReadAdaptivePd(const ObjectFields& fields, bool active, int d, AdaptivePdOptions& options) {
  const auto read = [&fields, active](const char* key, auto& target, auto reader) {
    if (!active) return;
    if (const Json* value = fields.Find(key)) target = reader(*value, fields.PathOf(key));
  };
  options = AdaptivePdOptions{};
  read("iterations", options.max_iterations, ReadInt);
  read("eta", options.eta, ReadNumber);
  read("error_unit", options.error_unit, ReadNumber);
  read("epsilon", options.epsilon, ReadNumber);
  read("delta", options.delta, ReadNumber);
  read("gain_floor", options.gain_floor, ReadNumber);
  options.initial_theta = Eigen::VectorXd::Zero(d);
  read("initial_theta", options.initial_theta, ReadVector);
}

AlgorithmSpec ReadAlgorithm(const Json& json, const PlantSpec& plant, const PolicySpec& policy) {
  const ObjectFields fields(json, "algorithm");
  AlgorithmSpec spec;
  spec.type = ReadType(fields, spec.type, internal::kAlgorithmTypes, "algorithm type");
  const bool gradient = spec.is_gradient();
  const bool adaptive_pd = spec.is_adaptive_pd();
  fields.RejectUnknownKeys(gradient      ? internal::kGradientKeys
                           : adaptive_pd ? internal::kAdaptivePdKeys
                                         : internal::kPmmhKeys,
                           "for type '" + spec.type + "'");
  const int d = internal::ParameterDim(plant, policy);
  ReadPmmh(fields, spec.is_pmmh(), plant, policy, spec);
  ReadGradient(fields, gradient, spec.type, d, spec.gradient);
  ReadAdaptivePd(fields, adaptive_pd, d, spec.adaptive_pd);
  return spec;
}

// "groups": ["thesis-5.2-quadratic", ...]; the validator checks the names.
std::vector<std::string> ReadGroups(const Json& json) {
  if (!json.is_array()) {
    throw ExperimentError("groups", "expected an array of group names (strings), got " +
                                        internal::Describe(json));
  }
  std::vector<std::string> groups;
  for (std::size_t i = 0; i < json.size(); ++i) {
    groups.push_back(ReadString(json[i], internal::IndexPath("groups", i)));
  }
  return groups;
}

// "reference": {"figure", "value" | "note", "unit", "source"} (ReferenceFigure); the validator
// checks that the strings are given and exactly one of value and note.
ReferenceFigure ReadReference(const Json& json) {
  const ObjectFields fields(json, "reference");
  fields.RejectUnknownKeys({"figure", "value", "unit", "note", "source"});
  ReferenceFigure reference;
  const Json* value = nullptr;
  if ((value = fields.Find("figure"))) reference.figure = ReadString(*value, "reference.figure");
  if ((value = fields.Find("value"))) reference.value = ReadNumber(*value, "reference.value");
  if ((value = fields.Find("unit"))) reference.unit = ReadString(*value, "reference.unit");
  if ((value = fields.Find("note"))) reference.note = ReadString(*value, "reference.note");
  if ((value = fields.Find("source"))) reference.source = ReadString(*value, "reference.source");
  return reference;
}

Experiment ReadExperiment(const Json& document) {
  if (!document.is_object()) {
    throw ExperimentError("", "expected an experiment (a JSON object {...}) at the top level, "
                              "got " + internal::Describe(document));
  }
  const ObjectFields fields(document, "");
  fields.RejectUnknownKeys({"name", "description", "groups", "reference", "plant", "policy",
                            "reward", "horizon", "gamma", "kappa", "seed", "algorithm"});
  Experiment experiment;
  const Json* value = nullptr;
  if ((value = fields.Find("name"))) experiment.name = ReadString(*value, "name");
  if ((value = fields.Find("description"))) {
    experiment.description = ReadString(*value, "description");
  }
  if ((value = fields.Find("groups"))) experiment.groups = ReadGroups(*value);
  if ((value = fields.Find("reference"))) experiment.reference = ReadReference(*value);
  experiment.plant =
      ReadPlant(fields.Require("plant", "required, e.g. {\"type\": \"cart_pole\"}"));
  experiment.policy = ReadPolicy(ObjectOrEmpty(fields, "policy"));
  experiment.reward = internal::ReadReward(ObjectOrEmpty(fields, "reward"), experiment.plant);
  if ((value = fields.Find("horizon"))) experiment.horizon = ReadInt(*value, "horizon");
  if ((value = fields.Find("gamma"))) experiment.gamma = ReadNumber(*value, "gamma");
  if ((value = fields.Find("kappa"))) experiment.kappa = ReadNumber(*value, "kappa");
  if ((value = fields.Find("seed"))) experiment.seed = internal::ReadUnsigned(*value, "seed");
  experiment.algorithm = ReadAlgorithm(ObjectOrEmpty(fields, "algorithm"), experiment.plant,
                                       experiment.policy);
  return experiment;
}

// Lists box bounds in the plant's state order, whatever order the file used, so that an
// experiment compares equal to its written-out and re-read self.
void SortBox(Experiment& experiment) {
  const std::vector<std::string> names = internal::MakePlant(experiment.plant)->state_names();
  const auto index = [&names](const BoxBoundSpec& bound) {
    return std::find(names.begin(), names.end(), bound.state) - names.begin();
  };
  std::stable_sort(experiment.reward.box.begin(), experiment.reward.box.end(),
                   [&index](const BoxBoundSpec& a, const BoxBoundSpec& b) {
                     return index(a) < index(b);
                   });
}

}  // namespace

Experiment ParseExperiment(const std::string& json_text) {
  Experiment experiment = ReadExperiment(internal::ParseJsonDocument(json_text));
  ValidateExperiment(experiment);
  SortBox(experiment);
  return experiment;
}

Experiment LoadExperimentFile(const std::string& path) {
  const auto fail = [&path](const std::string& reason) {
    throw ExperimentError("", "cannot read experiment file '" + path + "': " + reason);
  };
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) fail("it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(errno != 0 ? std::strerror(errno) : "cannot open it");
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxFileBytes) fail("larger than 16 MiB, not an experiment file");
  }
  if (in.bad()) fail("read error");
  return ParseExperiment(text);
}

}  // namespace bps
