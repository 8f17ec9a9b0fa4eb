#include "experiment/types/algorithms/pmmh_type.h"

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "experiment/experiment.h"
#include "experiment/json/value_checks.h"
#include "experiment/run/pmmh_runner.h"
#include "experiment/schema/general_options.h"
#include "experiment/types/algorithms/filter_fields.h"
#include "experiment/types/algorithms/pmmh_adaptive_fields.h"
#include "experiment/types/descriptors.h"
#include "experiment/types/number_fields.h"
#include "experiment/types/registry.h"

// See cart_pole_type.cpp: lupdate extracts the strings by this macro's name.
#define QT_TRANSLATE_NOOP(context, text) text

namespace bps {

namespace {

using internal::Json;
using Kind = OptionEditorKind;

// rho = 1 would freeze u for ever (the chain would not target the posterior); 1 - 1e-5 keeps
// u moving with a correlation beyond any useful setting.
constexpr double kMaximumRho = 0.99999;

// Prior N(0, 1000 I) of thesis 5.2, used for every plant and policy: weakly informative for
// gains of order 10-100 (and for the fuzzy controller's k_e, k_d of order 1-10).
constexpr double kDefaultPriorVariance = 1000.0;


enum Row {
  kIterations,
  kParticles,
  kResampling,
  kEssThreshold,
  kRho,
  kProposalCov,
  kPriorMean,
  kPriorCov,
  kChains
};

const std::vector<OptionEntry>& Rows() {
  // The filter's three rows (filter_fields.h) after the first, in the Row order.
  static const std::vector<OptionEntry> rows = [] {
    std::vector<OptionEntry> all = {
        {"algorithm.iterations", QT_TRANSLATE_NOOP("OptionSchema", "Iterations"), "",
         QT_TRANSLATE_NOOP("OptionSchema",
                           "MCMC iterations of Algorithm 6, one proposal each "
                           "(thesis 5.2: 50,000)."),
         Kind::kInteger, 1},
    };
    all.insert(all.end(), internal::FilterRows().begin(), internal::FilterRows().end());
    all.insert(all.end(), {
        {"algorithm.rho", QT_TRANSLATE_NOOP("OptionSchema", "Noise correlation (rho)"), "",
         QT_TRANSLATE_NOOP("OptionSchema",
                           "Correlated pseudo-marginal MH: the estimator's random numbers move with "
                           "theta, u' = rho u + sqrt(1 - rho^2) eps, so estimates at nearby gains "
                           "agree and far more proposals are accepted (try 0.99). 0 is ordinary "
                           "PMMH."),
         Kind::kNumber, 0, kMaximumRho},
        {"algorithm.proposal_cov", QT_TRANSLATE_NOOP("OptionSchema", "Proposal covariance"), "",
         QT_TRANSLATE_NOOP("OptionSchema",
                           "Sigma_q, random-walk proposal covariance: theta' ~ N(theta, Sigma_q) "
                           "(Alg. 6; thesis 5.2: diag(10, 1, 1, 1)); positive definite."),
         Kind::kMatrix, kNoLimit, kNoLimit, true},
        {"algorithm.prior_mean", QT_TRANSLATE_NOOP("OptionSchema", "Prior mean"), "",
         QT_TRANSLATE_NOOP("OptionSchema",
                           "m_mu of the prior mu(theta) = N(m_mu, Sigma_mu) (thesis 5.2: 0)."),
         Kind::kVector},
        {"algorithm.prior_cov", QT_TRANSLATE_NOOP("OptionSchema", "Prior covariance"), "",
         QT_TRANSLATE_NOOP("OptionSchema",
                           "Sigma_mu of the prior, positive definite (thesis 5.2: 1000 I)."),
         Kind::kMatrix, kNoLimit, kNoLimit, true},
        {"algorithm.chains", QT_TRANSLATE_NOOP("OptionSchema", "Chains"), "",
         QT_TRANSLATE_NOOP("OptionSchema",
                           "Independent chains run in parallel, each with its own random numbers; "
                           "chains after the first start at a draw from the prior (the thesis: 1)."),
         Kind::kInteger, 1},
    });
    return all;
  }();
  return rows;
}

class PmmhType final : public AlgorithmType {
 public:
  const char* name() const override { return "pmmh"; }
  TypeLabel label() const override {
    return {"PMMH", QT_TRANSLATE_NOOP("OptionSchema",
                                      "Pseudo-marginal Metropolis-Hastings with a particle "
                                      "filter's estimate of J (Algorithms 6, 7).")};
  }
  const std::vector<OptionEntry>& options() const override {
    static const std::vector<OptionEntry> rows = [] {
      // The adaptive keys follow proposal_cov, the pre-run's covariance.
      std::vector<OptionEntry> all(Rows().begin(), Rows().begin() + kProposalCov + 1);
      const std::vector<OptionEntry>& adaptive = internal::AdaptiveRows();
      all.insert(all.end(), adaptive.begin(), adaptive.end());
      all.insert(all.end(), Rows().begin() + kProposalCov + 1, Rows().end());
      all.push_back(internal::GeneralOptionRow("algorithm.initial_theta"));
      return all;
    }();
    return rows;
  }

  AlgorithmSpec Read(const internal::ObjectFields& fields,
                     const AlgorithmContext& context) const override {
    std::vector<std::string> keys = {"type",         "iterations", "particles", "resampling",
                                     "ess_threshold", "rho", "proposal_cov"};
    const std::vector<std::string>& adaptive_keys = internal::AdaptiveKeys();
    keys.insert(keys.end(), adaptive_keys.begin(), adaptive_keys.end());
    keys.insert(keys.end(), {"prior_mean", "prior_cov", "initial_theta", "chains",
                             "initial_thetas"});
    fields.RejectUnknownKeys(keys, "for type 'pmmh'");
    const auto read = [&fields](const char* key, auto& target, auto reader) {
      if (const Json* value = fields.Find(key)) target = reader(*value, fields.PathOf(key));
    };
    PmmhSpec spec;
    MetropolisHastingsOptions& mh = spec.mh;
    ParticleFilterOptions& filter = spec.filter;
    mh.iterations = 5000;
    read("iterations", mh.iterations, internal::ReadInt);
    filter = internal::ReadFilterFields(fields);
    read("rho", spec.rho, internal::ReadNumber);

    const int d = context.parameter_dim;
    const std::optional<Eigen::MatrixXd> proposal =
        context.plant->DefaultProposalCov(*context.policy);
    if (proposal) {
      mh.proposal_cov = *proposal;
    } else if (fields.Find("proposal_cov") == nullptr) {
      fields.Require("proposal_cov",
                     std::string("required for a ") + context.plant->name() +
                         " plant (no default)");
    }
    read("proposal_cov", mh.proposal_cov, internal::ReadMatrix);
    spec.adaptive = internal::ReadAdaptive(fields, d);
    mh.prior_mean = Eigen::VectorXd::Zero(d);
    read("prior_mean", mh.prior_mean, internal::ReadVector);
    mh.prior_cov = kDefaultPriorVariance * Eigen::MatrixXd::Identity(d, d);
    read("prior_cov", mh.prior_cov, internal::ReadMatrix);
    mh.initial_theta = Eigen::VectorXd::Zero(d);
    read("initial_theta", mh.initial_theta, internal::ReadVector);
    spec.chains = kDefaultChains;
    read("chains", spec.chains, internal::ReadInt);
    if (const Json* starts = fields.Find("initial_thetas")) {
      spec.initial_thetas = internal::ReadMatrix(*starts, fields.PathOf("initial_thetas"));
    }
    return AlgorithmSpec(name(), spec);
  }

  void Write(const AlgorithmSpec& algorithm, Json& json) const override {
    const PmmhSpec& spec = algorithm.As<PmmhSpec>();
    json["iterations"] = spec.mh.iterations;
    internal::WriteFilterFields(spec.filter, json);
    json["rho"] = spec.rho;
    json["proposal_cov"] = internal::MatrixToJson(spec.mh.proposal_cov);
    internal::WriteAdaptive(spec.adaptive, json);
    json["prior_mean"] = internal::VectorToJson(spec.mh.prior_mean);
    json["prior_cov"] = internal::MatrixToJson(spec.mh.prior_cov);
    json["initial_theta"] = internal::VectorToJson(spec.mh.initial_theta);
    json["chains"] = spec.chains;
    if (spec.initial_thetas) json["initial_thetas"] = internal::MatrixToJson(*spec.initial_thetas);
  }

  void Validate(const AlgorithmSpec& algorithm, const AlgorithmContext& context) const override {
    const PmmhSpec& spec = algorithm.As<PmmhSpec>();
    const MetropolisHastingsOptions& mh = spec.mh;
    const int d = context.parameter_dim;
    internal::CheckInRange(mh.iterations, Rows()[kIterations], "algorithm.iterations");
    internal::ValidateFilterFields(spec.filter);
    internal::CheckInRange(spec.rho, Rows()[kRho], "algorithm.rho");
    if (!(spec.rho <= kMaximumRho)) {
      throw ExperimentError("algorithm.rho",
                            "must be in [0, 1), at most 0.99999 (rho = 1 would never move the "
                            "estimator's random numbers), got " + internal::FormatNumber(spec.rho));
    }
    internal::CheckSize(mh.proposal_cov, d, d, "algorithm.proposal_cov");
    internal::CheckSymmetricPd(mh.proposal_cov, "algorithm.proposal_cov");
    internal::CheckSize(mh.prior_mean, d, "algorithm.prior_mean");
    internal::CheckFinite(mh.prior_mean, "algorithm.prior_mean");
    internal::CheckSize(mh.prior_cov, d, d, "algorithm.prior_cov");
    internal::CheckSymmetricPd(mh.prior_cov, "algorithm.prior_cov");
    internal::CheckSize(mh.initial_theta, d, "algorithm.initial_theta");
    internal::CheckFinite(mh.initial_theta, "algorithm.initial_theta");
    internal::CheckInRange(spec.chains, Rows()[kChains], "algorithm.chains");
    if (spec.initial_thetas) {
      internal::CheckSize(*spec.initial_thetas, spec.chains, d, "algorithm.initial_thetas");
      internal::CheckFinite(*spec.initial_thetas, "algorithm.initial_thetas");
    }
    if (spec.adaptive) internal::ValidateAdaptive(*spec.adaptive);
    // The options' own checks, as a guard should they learn rules this file does not know.
    std::string error;
    if (!spec.filter.IsValid(&error) || !mh.IsValid(&error) ||
        (spec.adaptive && !spec.adaptive->IsValid(&error))) {
      throw ExperimentError("algorithm", error);
    }
  }

  int iterations(const AlgorithmSpec& spec) const override {
    return spec.As<PmmhSpec>().mh.iterations;
  }
  void set_iterations(AlgorithmSpec& spec, int count) const override {
    spec.As<PmmhSpec>().mh.iterations = count;
  }
  const char* table_name() const override { return "samples.csv"; }
  int rollouts_per_iteration(const AlgorithmSpec& spec) const override {
    return spec.As<PmmhSpec>().filter.particles;
  }
  bool evaluates_initial_state() const override { return true; }
  bool uses_kappa() const override { return true; }
  std::vector<std::string> counts() const override { return {"particles", "chains"}; }
  bool SetCount(AlgorithmSpec& spec, const std::string& key, int value) const override {
    PmmhSpec& pmmh = spec.As<PmmhSpec>();
    if (key == "particles") {
      pmmh.filter.particles = value;
    } else if (key == "chains") {
      pmmh.chains = value;
      // Starts given for another number of chains no longer fit: the defaults take over.
      if (pmmh.initial_thetas && pmmh.initial_thetas->rows() != value) {
        pmmh.initial_thetas.reset();
      }
    } else {
      return false;
    }
    return true;
  }
  std::unique_ptr<ExperimentRunner> MakeRunner(
      const ExperimentModel& model, std::optional<std::uint64_t> seed_override) const override {
    return std::make_unique<PmmhRunner>(model, seed_override);
  }
};

}  // namespace

AdaptiveMetropolisOptions DefaultAdaptiveOptions(int dimension) {
  AdaptiveMetropolisOptions options;
  options.initial_scale = 2.38 * 2.38 / std::max(dimension, 1);
  return options;
}

const AlgorithmType& PmmhAlgorithmType() {
  static const PmmhType type;
  return type;
}

}  // namespace bps
