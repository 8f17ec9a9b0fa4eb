#pragma once
/// Internal to the experiment layer: what each plant, policy, reward and algorithm type of an
/// experiment file knows about itself. One descriptor per type, defined in one file pair under
/// types/plants/, types/policies/, types/rewards/ or types/algorithms/, listed by one line in
/// its kind's table (types/registry.cpp). The generic reader, writer, validator, option schema
/// and runner factory ask the descriptors; nothing else compares type names.
///
/// A descriptor reads its section's keys (rejecting any other), writes them all, checks them
/// (ExperimentError with the JSON path), supplies its defaults and its option-schema rows, and
/// builds the model object. Only core/experiment/*.cpp include this header.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "experiment/json/json_fields.h"
#include "experiment/schema/option_entry.h"
#include "experiment/type_spec.h"
#include "experiment/types/rewards/box_spec.h"

namespace bps {

class ExperimentModel;
class ExperimentRunner;
class Plant;
class Policy;
class Reward;
class PolicyType;

/// What a descriptor shows in a form's type choice.
struct TypeLabel {
  const char* label;    ///< "Cart-pole" (marked for translation in the descriptor's file)
  const char* tooltip;  ///< "Inverted pendulum on a cart, thesis 5.2.1 (table 5.2)."
};

/// A plant's task settings that other sections take as defaults (thesis 5.2 for the
/// cart-pole); a plant without them makes a file give those keys.
struct TaskDefaults {
  Eigen::MatrixXd Q;                    ///< quadratic rewards: ds x ds
  Eigen::MatrixXd C;                    ///< quadratic rewards: da x da
  std::vector<BoxBoundSpec> region;     ///< the interval and bounded quadratic rewards' box
  std::vector<BoxBoundSpec> absolute_region;  ///< the absolute reward's box
  std::vector<double> state_weights;    ///< the absolute reward's, one per state
  std::vector<double> action_weights;   ///< one per action
};

/// ds and da as a spec states them, without building the plant (0 when too broken to say).
struct PlantDimensions {
  int states = 0;
  int actions = 0;
};

class PlantType {
 public:
  virtual ~PlantType() = default;
  virtual const char* name() const = 0;
  virtual TypeLabel label() const = 0;
  /// Rows for "plant.KEY", in the documented key order ("plant.type" is the general table's).
  virtual const std::vector<OptionEntry>& options() const = 0;
  /// The spec from the section's keys (every absent key its default); throws on an unknown key.
  virtual PlantSpec Read(const internal::ObjectFields& fields) const = 0;
  /// Every key but "type" into `json`.
  virtual void Write(const PlantSpec& spec, internal::Json& json) const = 0;
  virtual void Validate(const PlantSpec& spec) const = 0;
  virtual PlantDimensions Dimensions(const PlantSpec& spec) const = 0;
  /// Requires a valid spec.
  virtual std::unique_ptr<Plant> Make(const PlantSpec& spec) const = 0;
  /// The task's defaults for the reward; nullptr when the plant has none.
  virtual const TaskDefaults* task_defaults() const { return nullptr; }
  /// Sigma_q's default for `policy` on this plant; nullopt when a file must give it.
  virtual std::optional<Eigen::MatrixXd> DefaultProposalCov(const PolicyType& policy) const;
};

class PolicyType {
 public:
  virtual ~PolicyType() = default;
  virtual const char* name() const = 0;
  virtual TypeLabel label() const = 0;
  virtual const std::vector<OptionEntry>& options() const = 0;
  virtual PolicySpec Read(const internal::ObjectFields& fields) const = 0;
  virtual void Write(const PolicySpec& spec, internal::Json& json) const = 0;
  /// Checks the spec against the built plant it will drive.
  virtual void Validate(const PolicySpec& spec, const Plant& plant) const = 0;
  /// d, the length of theta, for a plant of `plant`'s dimensions.
  virtual int ParameterDim(const PolicySpec& spec, const PlantDimensions& plant) const = 0;
  virtual std::unique_ptr<Policy> Make(const PolicySpec& spec, const Plant& plant) const = 0;
};

class RewardType {
 public:
  virtual ~RewardType() = default;
  virtual const char* name() const = 0;
  virtual TypeLabel label() const = 0;
  virtual const std::vector<OptionEntry>& options() const = 0;
  /// `plant` gives the defaults (TaskDefaults) or, without them, the name in the message
  /// "required for a linear_gaussian plant (no default)".
  virtual RewardSpec Read(const internal::ObjectFields& fields, const PlantType& plant) const = 0;
  virtual void Write(const RewardSpec& spec, internal::Json& json) const = 0;
  virtual void Validate(const RewardSpec& spec, const Plant& plant) const = 0;
  virtual std::unique_ptr<Reward> Make(const RewardSpec& spec, const Plant& plant) const = 0;
  /// The box of state bounds, in the plant's state order after parsing; nullptr when the type
  /// has none.
  virtual std::vector<BoxBoundSpec>* box(RewardSpec& spec) const = 0;
};

/// What an algorithm's options depend on.
struct AlgorithmContext {
  const PlantType* plant = nullptr;
  const PolicyType* policy = nullptr;
  int parameter_dim = 0;  ///< d, the length of theta
};

class AlgorithmType {
 public:
  virtual ~AlgorithmType() = default;
  virtual const char* name() const = 0;
  virtual TypeLabel label() const = 0;
  virtual const std::vector<OptionEntry>& options() const = 0;
  virtual AlgorithmSpec Read(const internal::ObjectFields& fields,
                             const AlgorithmContext& context) const = 0;
  virtual void Write(const AlgorithmSpec& spec, internal::Json& json) const = 0;
  virtual void Validate(const AlgorithmSpec& spec, const AlgorithmContext& context) const = 0;
  /// The count `--iterations` sets: proposals, gradient batches, adaptive-PD runs at most.
  virtual int iterations(const AlgorithmSpec& spec) const = 0;
  virtual void set_iterations(AlgorithmSpec& spec, int count) const = 0;
  /// The table a run writes: "samples.csv" for draws from a posterior, "learning.csv" for an
  /// optimiser's path.
  virtual const char* table_name() const = 0;
  /// Rollouts one iteration simulates: PMMH its particles, a gradient method its batch.
  virtual int rollouts_per_iteration(const AlgorithmSpec& spec) const = 0;
  /// True when the run also evaluates its starting point (PMMH's iteration 0).
  virtual bool evaluates_initial_state() const { return false; }
  /// Rollouts before the first iteration: by default one iteration's when the run evaluates
  /// its starting point (PMMH's N), else none; tempered SMC its initial population's M N.
  virtual long long initial_rollouts(const AlgorithmSpec& spec) const {
    return evaluates_initial_state() ? rollouts_per_iteration(spec) : 0;
  }
  /// True when kappa, the posterior's inverse temperature, changes the run (MCMC targets
  /// exp(kappa R)); a gradient method ignores it.
  virtual bool uses_kappa() const { return false; }
  /// The counts a user may override on the command line ("particles", "episodes").
  virtual std::vector<std::string> counts() const { return {}; }
  /// Sets one of counts(); false when the type has no such count.
  virtual bool SetCount(AlgorithmSpec& spec, const std::string& key, int value) const;
  /// The runner of `model`'s experiment (whose algorithm is of this type); see
  /// run/experiment_runner.h. `model` must outlive it.
  virtual std::unique_ptr<ExperimentRunner> MakeRunner(
      const ExperimentModel& model, std::optional<std::uint64_t> seed_override) const = 0;
};

}  // namespace bps
