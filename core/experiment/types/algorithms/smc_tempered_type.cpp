#include "experiment/types/algorithms/smc_tempered_type.h"

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "experiment/experiment.h"
#include "experiment/json/value_checks.h"
#include "experiment/run/smc_runner.h"
#include "experiment/types/algorithms/filter_fields.h"
#include "experiment/types/descriptors.h"
#include "experiment/types/number_fields.h"
#include "experiment/types/registry.h"

// See cart_pole_type.cpp: lupdate extracts the strings by this macro's name.
#define QT_TRANSLATE_NOOP(context, text) text

namespace bps {

namespace {

using internal::Json;
using Kind = OptionEditorKind;

// As PMMH's (pmmh_type.cpp): rho = 1 would freeze u for ever.
constexpr double kMaximumRho = 0.99999;
// Prior N(0, 1000 I) of thesis 5.2, PMMH's default, so the two samplers start alike.
constexpr double kDefaultPriorVariance = 1000.0;
constexpr int kDefaultPopulation = 500;
constexpr int kDefaultStages = 100;


enum Row {
  kPopulation,
  kParticles,
  kResampling,
  kEssThreshold,
  kTargetEss,
  kSchedule,
  kFinalBeta,
  kMoves,
  kProposalScale,
  kRho,
  kStages,
  kPriorMean,
  kPriorCov
};

const std::vector<OptionEntry>& Rows() {
  // The filter's three rows (filter_fields.h) after the first, in the Row order.
  static const std::vector<OptionEntry> rows = [] {
    std::vector<OptionEntry> all = {
        {"algorithm.population", QT_TRANSLATE_NOOP("OptionSchema", "Population"), "",
         QT_TRANSLATE_NOOP("OptionSchema",
                           "M theta-particles carried from the prior to the posterior (>= 2; "
                           "default 500)."),
         Kind::kInteger, 2},
    };
    all.insert(all.end(), internal::FilterRows().begin(), internal::FilterRows().end());
    all.insert(all.end(), {
        {"algorithm.target_ess", QT_TRANSLATE_NOOP("OptionSchema", "Target ESS"), "",
         QT_TRANSLATE_NOOP("OptionSchema",
                           "The fraction of M each stage's reweighting keeps as effective sample "
                           "size, in (0, 1); the next temperature is found by bisection "
                           "(default 0.5)."),
         Kind::kNumber, 0, 1, false, true},
        {"algorithm.schedule", QT_TRANSLATE_NOOP("OptionSchema", "Fixed schedule"), "",
         QT_TRANSLATE_NOOP("OptionSchema",
                           "Optional fixed temperatures beta_1 < ... < beta_S, the last equal to "
                           "the final beta; empty: adaptive temperatures."),
         Kind::kVector},
        {"algorithm.final_beta", QT_TRANSLATE_NOOP("OptionSchema", "Final beta"), "",
         QT_TRANSLATE_NOOP("OptionSchema",
                           "The last temperature, in (0, 1]; 1 (default) targets the posterior "
                           "mu(theta) J(theta), so kappa keeps its meaning."),
         Kind::kNumber, 0, 1, false, true},
        {"algorithm.moves", QT_TRANSLATE_NOOP("OptionSchema", "Moves per stage"), "",
         QT_TRANSLATE_NOOP("OptionSchema",
                           "K pseudo-marginal MH moves of every particle at every stage "
                           "(default 5)."),
         Kind::kInteger, 1},
        {"algorithm.proposal_scale", QT_TRANSLATE_NOOP("OptionSchema", "Proposal scale"), "",
         QT_TRANSLATE_NOOP("OptionSchema",
                           "c of the moves' random walk N(theta, c^2 Sigma), Sigma the "
                           "population's covariance; 0 (default) means 2.38 / sqrt(d)."),
         Kind::kNumber, 0},
        {"algorithm.rho", QT_TRANSLATE_NOOP("OptionSchema", "Noise correlation (rho)"), "",
         QT_TRANSLATE_NOOP("OptionSchema",
                           "Correlated moves: each particle's estimator noise moves with it, "
                           "u' = rho u + sqrt(1 - rho^2) eps (try 0.99); 0 draws fresh noise. "
                           "Needs a simulated plant."),
         Kind::kNumber, 0, kMaximumRho},
        {"algorithm.stages", QT_TRANSLATE_NOOP("OptionSchema", "Stages at most"), "",
         QT_TRANSLATE_NOOP("OptionSchema",
                           "The run stops after this many stages even before the final beta "
                           "(default 100); an adaptive run usually ends much earlier."),
         Kind::kInteger, 1},
        {"algorithm.prior_mean", QT_TRANSLATE_NOOP("OptionSchema", "Prior mean"), "",
         QT_TRANSLATE_NOOP("OptionSchema",
                           "m_mu of the prior mu(theta) = N(m_mu, Sigma_mu) the population is "
                           "drawn from (thesis 5.2: 0)."),
         Kind::kVector},
        {"algorithm.prior_cov", QT_TRANSLATE_NOOP("OptionSchema", "Prior covariance"), "",
         QT_TRANSLATE_NOOP("OptionSchema",
                           "Sigma_mu of the prior, positive definite (thesis 5.2: 1000 I)."),
         Kind::kMatrix, kNoLimit, kNoLimit, true},
    });
    return all;
  }();
  return rows;
}

std::string Path(Row row) { return Rows()[row].path; }

// An open interval (0, 1): CheckInRange knows (0, 1] only.
void CheckOpenUnitInterval(double value, Row row) {
  if (value > 0.0 && value < 1.0) return;  // false for NaN
  throw ExperimentError(Path(row), "must be in (0, 1), got " + internal::FormatNumber(value));
}

void CheckSchedule(const std::vector<double>& schedule, double final_beta) {
  const std::string path = Path(kSchedule);
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    const std::string element = path + "[" + std::to_string(i) + "]";
    const double beta = schedule[i];
    if (!(beta > 0.0 && beta <= final_beta)) {
      throw ExperimentError(element, "a temperature must be in (0, final_beta = " +
                                         internal::FormatNumber(final_beta) + "], got " +
                                         internal::FormatNumber(beta));
    }
    if (i > 0 && !(beta > schedule[i - 1])) {
      throw ExperimentError(element, "the temperatures must increase strictly, but " +
                                         internal::FormatNumber(beta) + " follows " +
                                         internal::FormatNumber(schedule[i - 1]));
    }
  }
  if (!schedule.empty() && schedule.back() != final_beta) {
    throw ExperimentError(path, "must end at final_beta = " +
                                    internal::FormatNumber(final_beta) + ", but its last is " +
                                    internal::FormatNumber(schedule.back()));
  }
}

class SmcTemperedType final : public AlgorithmType {
 public:
  const char* name() const override { return "smc_tempered"; }
  TypeLabel label() const override {
    return {QT_TRANSLATE_NOOP("OptionSchema", "Tempered SMC"),
            QT_TRANSLATE_NOOP("OptionSchema",
                              "A population of gains carried from the prior to the posterior "
                              "through tempered targets mu J^beta, with pseudo-marginal moves "
                              "and the marginal likelihood on the way.")};
  }
  const std::vector<OptionEntry>& options() const override { return Rows(); }

  AlgorithmSpec Read(const internal::ObjectFields& fields,
                     const AlgorithmContext& context) const override {
    std::vector<std::string> keys = {"type"};
    for (const OptionEntry& row : Rows()) keys.push_back(internal::KeyOf(row));
    fields.RejectUnknownKeys(keys, "for type 'smc_tempered'");
    const auto read = [&fields](const char* key, auto& target, auto reader) {
      if (const Json* value = fields.Find(key)) target = reader(*value, fields.PathOf(key));
    };
    SmcTemperedSpec spec;
    TemperedSmcOptions& smc = spec.smc;
    ParticleFilterOptions& filter = spec.filter;
    smc.particles = kDefaultPopulation;
    read("population", smc.particles, internal::ReadInt);
    filter = internal::ReadFilterFields(fields);
    read("target_ess", smc.target_ess_fraction, internal::ReadNumber);
    read("schedule", smc.schedule, internal::ReadNumbers);
    read("final_beta", smc.final_beta, internal::ReadNumber);
    read("moves", smc.moves_per_stage, internal::ReadInt);
    read("proposal_scale", smc.proposal_scale, internal::ReadNumber);
    read("rho", smc.rho, internal::ReadNumber);
    spec.max_stages = kDefaultStages;
    read("stages", spec.max_stages, internal::ReadInt);
    const int d = context.parameter_dim;
    smc.prior_mean = Eigen::VectorXd::Zero(d);
    read("prior_mean", smc.prior_mean, internal::ReadVector);
    smc.prior_cov = kDefaultPriorVariance * Eigen::MatrixXd::Identity(d, d);
    read("prior_cov", smc.prior_cov, internal::ReadMatrix);
    SyncMaxStages(spec);
    return AlgorithmSpec(name(), spec);
  }

  void Write(const AlgorithmSpec& algorithm, Json& json) const override {
    const SmcTemperedSpec& spec = algorithm.As<SmcTemperedSpec>();
    const TemperedSmcOptions& smc = spec.smc;
    json["population"] = smc.particles;
    internal::WriteFilterFields(spec.filter, json);
    json["target_ess"] = smc.target_ess_fraction;
    json["schedule"] = smc.schedule;
    json["final_beta"] = smc.final_beta;
    json["moves"] = smc.moves_per_stage;
    json["proposal_scale"] = smc.proposal_scale;
    json["rho"] = smc.rho;
    json["stages"] = spec.max_stages;
    json["prior_mean"] = internal::VectorToJson(smc.prior_mean);
    json["prior_cov"] = internal::MatrixToJson(smc.prior_cov);
  }

  void Validate(const AlgorithmSpec& algorithm, const AlgorithmContext& context) const override {
    const SmcTemperedSpec& spec = algorithm.As<SmcTemperedSpec>();
    const TemperedSmcOptions& smc = spec.smc;
    const int d = context.parameter_dim;
    internal::CheckInRange(smc.particles, Rows()[kPopulation], Path(kPopulation));
    internal::ValidateFilterFields(spec.filter);
    CheckOpenUnitInterval(smc.target_ess_fraction, kTargetEss);
    internal::CheckInRange(smc.final_beta, Rows()[kFinalBeta], Path(kFinalBeta));
    CheckSchedule(smc.schedule, smc.final_beta);
    internal::CheckInRange(smc.moves_per_stage, Rows()[kMoves], Path(kMoves));
    internal::CheckInRange(smc.proposal_scale, Rows()[kProposalScale], Path(kProposalScale));
    if (!(smc.rho >= 0.0 && smc.rho <= kMaximumRho)) {
      throw ExperimentError(Path(kRho),
                            "must be in [0, 1), at most 0.99999 (rho = 1 would never move the "
                            "estimator's random numbers), got " +
                                internal::FormatNumber(smc.rho));
    }
    internal::CheckInRange(spec.max_stages, Rows()[kStages], Path(kStages));
    internal::CheckSize(smc.prior_mean, d, Path(kPriorMean));
    internal::CheckFinite(smc.prior_mean, Path(kPriorMean));
    internal::CheckSize(smc.prior_cov, d, d, Path(kPriorCov));
    internal::CheckSymmetricPd(smc.prior_cov, Path(kPriorCov));
    // The options' own checks, as a guard should they learn rules this file does not know.
    // The sampler's max_stages is the runner's business (SyncMaxStages), so the copy checked
    // here has it in step with "stages" whatever the caller did to the spec.
    TemperedSmcOptions options = smc;
    options.max_stages = spec.smc.max_stages;
    std::string error;
    if (!spec.filter.IsValid(&error) || !options.IsValid(&error)) {
      throw ExperimentError("algorithm", error);
    }
  }

  int iterations(const AlgorithmSpec& spec) const override {
    return spec.As<SmcTemperedSpec>().max_stages;
  }
  void set_iterations(AlgorithmSpec& spec, int count) const override {
    SmcTemperedSpec& smc = spec.As<SmcTemperedSpec>();
    smc.max_stages = count;
    SyncMaxStages(smc);
  }
  const char* table_name() const override { return "samples.csv"; }
  int rollouts_per_iteration(const AlgorithmSpec& algorithm) const override {
    const SmcTemperedSpec& spec = algorithm.As<SmcTemperedSpec>();
    return spec.smc.particles * spec.smc.moves_per_stage * spec.filter.particles;
  }
  // Stage 0: the prior draw and its M estimates of N rollouts each.
  bool evaluates_initial_state() const override { return true; }
  long long initial_rollouts(const AlgorithmSpec& algorithm) const override {
    const SmcTemperedSpec& spec = algorithm.As<SmcTemperedSpec>();
    return static_cast<long long>(spec.smc.particles) * spec.filter.particles;
  }
  bool uses_kappa() const override { return true; }
  std::vector<std::string> counts() const override { return {"population", "particles"}; }
  bool SetCount(AlgorithmSpec& spec, const std::string& key, int value) const override {
    SmcTemperedSpec& smc = spec.As<SmcTemperedSpec>();
    if (key == "population") {
      smc.smc.particles = value;
    } else if (key == "particles") {
      smc.filter.particles = value;
    } else {
      return false;
    }
    return true;
  }
  std::unique_ptr<ExperimentRunner> MakeRunner(
      const ExperimentModel& model, std::optional<std::uint64_t> seed_override) const override {
    return std::make_unique<SmcRunner>(model, seed_override);
  }

 private:
  // The runner stops at "stages" itself; the sampler's own stall guard sits one above it so
  // that it never fires first (smc_tempered_type.h).
  static void SyncMaxStages(SmcTemperedSpec& spec) {
    spec.smc.max_stages = spec.max_stages < 1 ? 1
                         : spec.max_stages < std::numeric_limits<int>::max() ? spec.max_stages + 1
                                                                          : spec.max_stages;
  }
};

}  // namespace

const AlgorithmType& SmcTemperedAlgorithmType() {
  static const SmcTemperedType type;
  return type;
}

}  // namespace bps
