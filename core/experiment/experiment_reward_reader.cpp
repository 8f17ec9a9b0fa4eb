#include "experiment/experiment_reward_reader.h"

#include "experiment/experiment_defaults.h"
#include "experiment/json_fields.h"

namespace bps::internal {

namespace {

// {"phi": [-0.2, 0.2], ...}, in file order (ParseExperiment sorts it by state later; the
// validator checks the names).
std::vector<BoxBoundSpec> ReadBox(const Json& json, const std::string& path) {
  const ObjectFields fields(json, path);
  std::vector<BoxBoundSpec> box;
  for (const auto& [state, value] : json.items()) {
    const std::string bound_path = JoinPath(path, state);
    if (!value.is_array() || value.size() != 2) {
      throw ExperimentError(bound_path, "expected [lower, upper], got " + Describe(value));
    }
    box.push_back({state, ReadNumber(value[0], IndexPath(bound_path, 0)),
                   ReadNumber(value[1], IndexPath(bound_path, 1))});
  }
  return box;
}

class RewardReader {
 public:
  RewardReader(const Json& json, const PlantSpec& plant)
      : fields_(json, "reward"), plant_(plant), cart_pole_(plant.type == "cart_pole") {}

  RewardSpec Read() {
    RewardSpec spec;
    const Json* type = fields_.Find("type");
    if (type != nullptr) spec.type = ReadString(*type, fields_.PathOf("type"));
    CheckKnownType(spec.type, kRewardTypes, "reward type", fields_.PathOf("type"));
    if (spec.type == "interval") {
      fields_.RejectUnknownKeys({"type", "box", "outside"});
      spec.box = Box(cart_pole_, CartPoleRegionBox());
      spec.outside = Number("outside", kDefaultIntervalOutside);
    } else if (spec.type == "absolute") {
      fields_.RejectUnknownKeys({"type", "state_weights", "action_weights", "box", "failure"});
      spec.state_weights = Weights("state_weights", CartPoleStateWeights());
      spec.action_weights = Weights("action_weights", CartPoleActionWeights());
      // No box is a valid choice for the absolute reward (only plant failures end an episode).
      spec.box = Box(true, cart_pole_ ? CartPoleAbsoluteBox() : std::vector<BoxBoundSpec>{});
      spec.failure = Number("failure", kDefaultAbsoluteFailure);
    } else {
      const bool bounded = spec.type == "bounded_quadratic";
      if (bounded) {
        fields_.RejectUnknownKeys({"type", "Q", "C", "box", "failure"});
      } else {
        fields_.RejectUnknownKeys({"type", "Q", "C", "failure"});
      }
      spec.Q = Matrix("Q", CartPoleQ());
      spec.C = Matrix("C", CartPoleC());
      if (bounded) spec.box = Box(cart_pole_, CartPoleRegionBox());
      spec.failure = Number("failure", kDefaultQuadraticFailure);
    }
    return spec;
  }

 private:
  // Throws "required for a linear_gaussian plant (no default)" for a plant without a default.
  const Json* FindOrRequire(const std::string& key, bool has_default) const {
    const Json* value = fields_.Find(key);
    if (value == nullptr && !has_default) {
      fields_.Require(key, "required for a " + plant_.type + " plant (no default)");
    }
    return value;
  }

  double Number(const std::string& key, double fallback) const {
    const Json* value = fields_.Find(key);
    return value == nullptr ? fallback : ReadNumber(*value, fields_.PathOf(key));
  }

  std::vector<double> Weights(const std::string& key, std::vector<double> cart_pole) const {
    const Json* value = FindOrRequire(key, cart_pole_);
    return value == nullptr ? cart_pole : ReadNumbers(*value, fields_.PathOf(key));
  }

  Eigen::MatrixXd Matrix(const std::string& key, Eigen::MatrixXd cart_pole) const {
    const Json* value = FindOrRequire(key, cart_pole_);
    return value == nullptr ? cart_pole : ReadMatrix(*value, fields_.PathOf(key));
  }

  std::vector<BoxBoundSpec> Box(bool has_default, std::vector<BoxBoundSpec> fallback) const {
    const Json* value = FindOrRequire("box", has_default);
    return value == nullptr ? fallback : ReadBox(*value, fields_.PathOf("box"));
  }

  ObjectFields fields_;
  const PlantSpec& plant_;
  bool cart_pole_;
};

}  // namespace

RewardSpec ReadReward(const Json& json, const PlantSpec& plant) {
  return RewardReader(json, plant).Read();
}

}  // namespace bps::internal
