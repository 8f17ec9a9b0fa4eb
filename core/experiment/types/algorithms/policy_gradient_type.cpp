#include "experiment/types/algorithms/policy_gradient_type.h"

#include <memory>

#include "experiment/experiment.h"
#include "experiment/json/value_checks.h"
#include "experiment/run/gradient_runner.h"
#include "experiment/schema/general_options.h"
#include "experiment/types/descriptors.h"
#include "experiment/types/number_fields.h"
#include "experiment/types/registry.h"
#include "gradients/policy_gradient.h"

// See cart_pole_type.cpp: lupdate extracts the strings by this macro's name.
#define QT_TRANSLATE_NOOP(context, text) text

namespace bps {

namespace {

using internal::Json;
using Kind = OptionEditorKind;
using O = PolicyGradientOptions;

// The normalised step alpha = sqrt(eps / g^T g) with eps = 0.1 when a file gives neither
// learning_rate nor eps: theta moves sqrt(0.1) = 0.32 per iteration whatever the gradient's
// scale (which differs by orders of magnitude between rewards and methods). 0.1 is what the
// thesis presets use where a method learns (GPOMDP on the cart-pole with the interval reward
// learned with 0.01-10; on the fuzzy controller 0.1 was the most reliable); parameters of
// another scale want another eps.
constexpr double kDefaultEps = 0.1;

const std::vector<std::string>& BaselineNames() {
  static const std::vector<std::string> names = {"optimal", "none"};
  return names;
}

enum Row { kIterations, kEpisodes, kLearningRate, kEps };

const std::vector<OptionEntry>& Rows() {
  static const std::vector<OptionEntry> rows = {
      {"algorithm.iterations", QT_TRANSLATE_NOOP("OptionSchema", "Iterations"), "",
       QT_TRANSLATE_NOOP("OptionSchema", "Gradient steps (thesis 5.2: 500; 5.1: 200)."),
       Kind::kInteger, 1},
      {"algorithm.episodes", QT_TRANSLATE_NOOP("OptionSchema", "Episodes per iteration"), "",
       QT_TRANSLATE_NOOP("OptionSchema", "H, episodes per gradient estimate (thesis 5.2: 100)."),
       Kind::kInteger, 1},
      {"algorithm.learning_rate", QT_TRANSLATE_NOOP("OptionSchema", "Learning rate"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "alpha of the fixed step theta += alpha g (Algorithms 1-3)."),
       Kind::kNumber, 0, kNoLimit, false, true},
      {"algorithm.eps", QT_TRANSLATE_NOOP("OptionSchema", "Normalised step"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "eps of the step alpha = sqrt(eps / g^T g): theta moves sqrt(eps) "
                         "per iteration whatever the gradient's scale (SPEC.md 6)."),
       Kind::kNumber, 0, kNoLimit, false, true},
      {"algorithm.baseline", QT_TRANSLATE_NOOP("OptionSchema", "Baseline"), "",
       QT_TRANSLATE_NOOP("OptionSchema",
                         "optimal: the per-component optimal baseline (Algorithms 1, 2); "
                         "none: plain returns. eNAC ignores it."),
       Kind::kChoice, kNoLimit, kNoLimit, false, false, &BaselineNames()},
  };
  return rows;
}

class PolicyGradientType final : public AlgorithmType {
 public:
  PolicyGradientType(GradientMethod method, TypeLabel label) : method_(method), label_(label) {}

  const char* name() const override {
    switch (method_) {
      case GradientMethod::kReinforce:
        return "reinforce";
      case GradientMethod::kGpomdp:
        return "gpomdp";
      case GradientMethod::kEnac:
        break;
    }
    return "enac";
  }
  TypeLabel label() const override { return label_; }
  const std::vector<OptionEntry>& options() const override {
    static const std::vector<OptionEntry> rows = [] {
      std::vector<OptionEntry> all = Rows();
      all.push_back(internal::GeneralOptionRow("algorithm.initial_theta"));
      return all;
    }();
    return rows;
  }

  AlgorithmSpec Read(const internal::ObjectFields& fields,
                     const AlgorithmContext& context) const override {
    fields.RejectUnknownKeys({"type", "iterations", "episodes", "learning_rate", "eps",
                              "baseline", "initial_theta"},
                             std::string("for type '") + name() + "'");
    const auto read = [&fields](const char* key, auto& target, auto reader) {
      if (const Json* value = fields.Find(key)) target = reader(*value, fields.PathOf(key));
    };
    O options;
    options.method = method_;
    options.iterations = 500;
    read("iterations", options.iterations, internal::ReadInt);
    options.episodes = 100;
    read("episodes", options.episodes, internal::ReadInt);
    const bool fixed = fields.Find("learning_rate") != nullptr;
    if (fixed && fields.Find("eps") != nullptr) {
      throw ExperimentError(fields.path(),
                            "learning_rate (a fixed step alpha) and eps (the normalised step "
                            "alpha = sqrt(eps / g^T g)) are both given; give one of them");
    }
    options.step_rule = fixed ? StepRule::kFixed : StepRule::kNormalised;
    read("learning_rate", options.learning_rate, internal::ReadNumber);
    options.eps = kDefaultEps;
    read("eps", options.eps, internal::ReadNumber);
    std::string baseline = BaselineName(Baseline::kOptimal);
    read("baseline", baseline, internal::ReadString);
    internal::CheckKnownName(baseline, BaselineNames(), "baseline", fields.PathOf("baseline"));
    options.baseline = *ParseBaseline(baseline);
    options.initial_theta = Eigen::VectorXd::Zero(context.parameter_dim);
    read("initial_theta", options.initial_theta, internal::ReadVector);
    return AlgorithmSpec(name(), options);
  }

  void Write(const AlgorithmSpec& algorithm, Json& json) const override {
    // Only the active step rule's number: the file must give exactly one of them.
    const O& options = algorithm.As<O>();
    json["iterations"] = options.iterations;
    json["episodes"] = options.episodes;
    if (options.step_rule == StepRule::kFixed) {
      json["learning_rate"] = options.learning_rate;
    } else {
      json["eps"] = options.eps;
    }
    json["baseline"] = BaselineName(options.baseline);
    json["initial_theta"] = internal::VectorToJson(options.initial_theta);
  }

  void Validate(const AlgorithmSpec& algorithm, const AlgorithmContext& context) const override {
    const O& options = algorithm.As<O>();
    internal::CheckInRange(options.iterations, Rows()[kIterations], "algorithm.iterations");
    internal::CheckInRange(options.episodes, Rows()[kEpisodes], "algorithm.episodes");
    if (options.step_rule == StepRule::kFixed) {
      internal::CheckInRange(options.learning_rate, Rows()[kLearningRate],
                             "algorithm.learning_rate");
    } else {
      internal::CheckInRange(options.eps, Rows()[kEps], "algorithm.eps");
    }
    internal::CheckSize(options.initial_theta, context.parameter_dim, "algorithm.initial_theta");
    internal::CheckFinite(options.initial_theta, "algorithm.initial_theta");
    std::string error;
    O checked = options;
    checked.method = method_;  // the type decides, whatever a hand-built spec says
    if (!checked.IsValid(&error)) throw ExperimentError("algorithm", error);
  }

  int iterations(const AlgorithmSpec& spec) const override { return spec.As<O>().iterations; }
  void set_iterations(AlgorithmSpec& spec, int count) const override {
    spec.As<O>().iterations = count;
  }
  const char* table_name() const override { return "learning.csv"; }
  int rollouts_per_iteration(const AlgorithmSpec& spec) const override {
    return spec.As<O>().episodes;
  }
  std::vector<std::string> counts() const override { return {"episodes"}; }
  bool SetCount(AlgorithmSpec& spec, const std::string& key, int value) const override {
    if (key != "episodes") return false;
    spec.As<O>().episodes = value;
    return true;
  }
  std::unique_ptr<ExperimentRunner> MakeRunner(
      const ExperimentModel& model, std::optional<std::uint64_t> seed_override) const override {
    return std::make_unique<GradientRunner>(model, seed_override);
  }

 private:
  GradientMethod method_;
  TypeLabel label_;
};

}  // namespace

const AlgorithmType& ReinforceAlgorithmType() {
  static const PolicyGradientType type(
      GradientMethod::kReinforce,
      {"REINFORCE",
       QT_TRANSLATE_NOOP("OptionSchema", "Episodic likelihood-ratio gradient (Algorithm 1).")});
  return type;
}

const AlgorithmType& GpomdpAlgorithmType() {
  static const PolicyGradientType type(
      GradientMethod::kGpomdp,
      {"GPOMDP", QT_TRANSLATE_NOOP("OptionSchema",
                                   "Per-time-step likelihood-ratio gradient (Algorithm 2).")});
  return type;
}

const AlgorithmType& EnacAlgorithmType() {
  static const PolicyGradientType type(
      GradientMethod::kEnac,
      {"eNAC", QT_TRANSLATE_NOOP("OptionSchema", "Episodic natural actor-critic (Algorithm 3).")});
  return type;
}

}  // namespace bps
