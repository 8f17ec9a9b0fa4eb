#include "experiment/types/plants/cart_pole_type.h"

#include <memory>

#include "experiment/experiment.h"
#include "experiment/types/descriptors.h"
#include "experiment/types/number_fields.h"
#include "experiment/types/plants/number_field_plant_type.h"
#include "experiment/types/policies/fuzzy_pd_policy_type.h"
#include "experiment/types/policies/linear_gaussian_policy_type.h"
#include "plants/cart_pole.h"

// lupdate extracts QT_TRANSLATE_NOOP(context, text) by name; the core has no Qt, so here the
// macro is the identity.
#define QT_TRANSLATE_NOOP(context, text) text

namespace bps {

namespace {

using internal::NumberField;
using Kind = OptionEditorKind;
using P = CartPoleParameters;

// The cart-pole's allowed pole angle, 12 deg in rad, and cart position (m): SPEC.md 5.
constexpr double kAngleLimit = 12.0 * 3.14159265358979323846 / 180.0;
constexpr double kPositionLimit = 1.5;

// Masses, length and step must be positive; friction, gravity and the initial spreads may be
// zero (a frictionless cart, no gravity, a fixed initial state).
OptionEntry Positive(OptionEntry row) {
  row.minimum = 0.0;
  row.exclusive_minimum = true;
  return row;
}

const std::vector<NumberField<P>>& Fields() {
  static const std::vector<NumberField<P>> fields = {
      {Positive({"plant.pole_mass", QT_TRANSLATE_NOOP("OptionSchema", "Pole mass"), "kg",
                 QT_TRANSLATE_NOOP("OptionSchema", "m in table 5.2 (0.5 kg)."), Kind::kNumber}),
       &P::pole_mass},
      {Positive({"plant.cart_mass", QT_TRANSLATE_NOOP("OptionSchema", "Cart mass"), "kg",
                 QT_TRANSLATE_NOOP("OptionSchema", "M in table 5.2 (0.5 kg)."), Kind::kNumber}),
       &P::cart_mass},
      {Positive({"plant.pole_length", QT_TRANSLATE_NOOP("OptionSchema", "Pole length"), "m",
                 QT_TRANSLATE_NOOP("OptionSchema",
                                   "l in table 5.2: the full length of a uniform rod (0.6 m)."),
                 Kind::kNumber}),
       &P::pole_length},
      {{"plant.cart_friction", QT_TRANSLATE_NOOP("OptionSchema", "Cart friction"), "N s/m",
        QT_TRANSLATE_NOOP("OptionSchema",
                          "b in table 5.2: viscous friction on the cart velocity (0.1 N s/m; "
                          "SPEC.md 3.1 puts it on p_dot, where its unit belongs)."),
        Kind::kNumber, 0},
       &P::cart_friction},
      {{"plant.gravity", QT_TRANSLATE_NOOP("OptionSchema", "Gravity"), "m/s²",
        QT_TRANSLATE_NOOP("OptionSchema", "g in table 5.2 (9.81 m/s²)."), Kind::kNumber, 0},
       &P::gravity},
      {Positive({"plant.dt", QT_TRANSLATE_NOOP("OptionSchema", "Time step"), "s",
                 QT_TRANSLATE_NOOP("OptionSchema",
                                   "Sampling time of the RK4 integration, the action held over "
                                   "a step (thesis 5.2: 0.01 s)."),
                 Kind::kNumber}),
       &P::dt},
      {{"plant.initial_phi_half_width", QT_TRANSLATE_NOOP("OptionSchema", "Initial angle spread"),
        "rad",
        QT_TRANSLATE_NOOP("OptionSchema",
                          "phi_1 ~ U(-w, w) (SPEC.md 3.1: 10 deg = 0.1745 rad; the thesis says "
                          "only \"a given random state\")."),
        Kind::kNumber, 0},
       &P::initial_phi_half_width},
      {{"plant.initial_p_half_width",
        QT_TRANSLATE_NOOP("OptionSchema", "Initial position spread"), "m",
        QT_TRANSLATE_NOOP("OptionSchema", "p_1 ~ U(-w, w) (SPEC.md 3.1: 0.5 m)."), Kind::kNumber,
        0},
       &P::initial_p_half_width},
      {{"plant.initial_phi_dot_half_width",
        QT_TRANSLATE_NOOP("OptionSchema", "Initial angular-rate spread"), "rad/s",
        QT_TRANSLATE_NOOP("OptionSchema", "phi_dot_1 ~ U(-w, w) (0: the pole starts at rest)."),
        Kind::kNumber, 0},
       &P::initial_phi_dot_half_width},
      {{"plant.initial_p_dot_half_width",
        QT_TRANSLATE_NOOP("OptionSchema", "Initial velocity spread"), "m/s",
        QT_TRANSLATE_NOOP("OptionSchema", "p_dot_1 ~ U(-w, w) (0: the cart starts at rest)."),
        Kind::kNumber, 0},
       &P::initial_p_dot_half_width},
  };
  return fields;
}

TaskDefaults MakeTaskDefaults() {
  TaskDefaults defaults;
  defaults.Q = Eigen::Vector4d(12.0, 1.25, 2.0, 0.25).asDiagonal();  // eq. (5.13), thesis 5.2
  defaults.C = Eigen::MatrixXd::Constant(1, 1, 0.01);
  defaults.region = {{"phi", -kAngleLimit, kAngleLimit}, {"p", -kPositionLimit, kPositionLimit}};
  // The thesis uses the absolute reward (eq. 5.9) in 5.1 for a controller of the pole angle
  // alone and gives no region; its weights ignore p. We end the episode when the pole falls
  // past the same 12 deg as the interval reward and leave the cart position free, since the
  // reward does not weigh it. A file can add "p" to the box.
  defaults.absolute_region = {{"phi", -kAngleLimit, kAngleLimit}};
  defaults.state_weights = {3.0, 0.85, 0.0, 0.0};  // eq. (5.9)
  defaults.action_weights = {0.1};
  return defaults;
}

class CartPoleType final : public internal::NumberFieldPlantType<P> {
 public:
  CartPoleType() : NumberFieldPlantType(Fields()) {}
  const char* name() const override { return "cart_pole"; }
  TypeLabel label() const override {
    return {QT_TRANSLATE_NOOP("OptionSchema", "Cart-pole"),
            QT_TRANSLATE_NOOP("OptionSchema",
                              "Inverted pendulum on a cart, thesis 5.2.1 (table 5.2).")};
  }
  PlantDimensions Dimensions(const PlantSpec&) const override { return {CartPole::kStateDim, 1}; }
  std::unique_ptr<Plant> Make(const PlantSpec& spec) const override {
    return std::make_unique<CartPole>(spec.As<P>());
  }
  const TaskDefaults* task_defaults() const override {
    static const TaskDefaults defaults = MakeTaskDefaults();
    return &defaults;
  }
  std::optional<Eigen::MatrixXd> DefaultProposalCov(const PolicyType& policy) const override {
    // Sigma_q = diag(10, 1, 1, 1) of thesis 5.2 for the gains on (phi, phi_dot, p, p_dot).
    if (&policy == &LinearGaussianPolicyType()) {
      return Eigen::MatrixXd(Eigen::Vector4d(10.0, 1.0, 1.0, 1.0).asDiagonal());
    }
    // The thesis tunes the fuzzy controller by gradients only and gives no Sigma_q. Near zero
    // the controller acts like the linear gain u = (C / E) k_e phi + (C / D) k_d phi_dot, i.e.
    // 6.4 k_e phi + 12.7 k_d phi_dot with the defaults; balancing gains of 15-40 N/rad and
    // 2-5 N s/rad mean k_e of 2-6 and k_d of 0.15-0.4. Steps of sd 1 and 0.32 cross that range
    // in a few accepted moves without leaping past it.
    if (&policy == &FuzzyPdPolicyType()) {
      return Eigen::MatrixXd(Eigen::Vector2d(1.0, 0.1).asDiagonal());
    }
    return std::nullopt;
  }
};

}  // namespace

const PlantType& CartPolePlantType() {
  static const CartPoleType type;
  return type;
}

}  // namespace bps
