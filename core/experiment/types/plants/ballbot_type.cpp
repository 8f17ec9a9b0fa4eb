#include "experiment/types/plants/ballbot_type.h"

#include <memory>

#include "experiment/experiment.h"
#include "experiment/types/descriptors.h"
#include "experiment/types/number_fields.h"
#include "experiment/types/plants/number_field_plant_type.h"
#include "experiment/types/policies/linear_gaussian_policy_type.h"
#include "plants/ballbot/ballbot.h"

// lupdate extracts QT_TRANSLATE_NOOP(context, text) by name; the core has no Qt, so here the
// macro is the identity.
#define QT_TRANSLATE_NOOP(context, text) text

namespace bps {

namespace {

using internal::NumberField;
using Kind = OptionEditorKind;
using P = BallbotParameters;

// Thesis eq. (5.19): the tilts' allowed range, 20 deg in rad.
constexpr double kTiltLimit = 20.0 * 3.14159265358979323846 / 180.0;

// Masses, lengths, inertias, the step and the tilt limit must be positive; gravity and the
// initial spreads may be zero.
OptionEntry Positive(OptionEntry row) {
  row.minimum = 0.0;
  row.exclusive_minimum = true;
  return row;
}

const std::vector<NumberField<P>>& Fields() {
  static const std::vector<NumberField<P>> fields = {
      {Positive({"plant.ball_radius", QT_TRANSLATE_NOOP("OptionSchema", "Ball radius"), "m",
        QT_TRANSLATE_NOOP("OptionSchema", "r_K of the ETH Rezero (SPEC.md 3.3: 0.125 m)."), Kind::kNumber}),
       &P::ball_radius},
      {Positive({"plant.ball_mass", QT_TRANSLATE_NOOP("OptionSchema", "Ball mass"), "kg",
        QT_TRANSLATE_NOOP("OptionSchema", "m_K (SPEC.md 3.3: 2.29 kg)."), Kind::kNumber}),
       &P::ball_mass},
      {Positive({"plant.ball_inertia", QT_TRANSLATE_NOOP("OptionSchema", "Ball inertia"), "kg m²",
        QT_TRANSLATE_NOOP("OptionSchema", "Theta_K about the ball's centre (SPEC.md 3.3: 0.0239 kg m²)."), Kind::kNumber}),
       &P::ball_inertia},
      {Positive({"plant.wheel_radius", QT_TRANSLATE_NOOP("OptionSchema", "Omniwheel radius"), "m",
        QT_TRANSLATE_NOOP("OptionSchema", "r_W (SPEC.md 3.3: 0.06 m)."), Kind::kNumber}),
       &P::wheel_radius},
      {Positive({"plant.wheel_inertia", QT_TRANSLATE_NOOP("OptionSchema", "Omniwheel inertia"), "kg m²",
        QT_TRANSLATE_NOOP("OptionSchema", "Theta_W of one omniwheel with its motor, about its axle (SPEC.md 3.3: 0.00315 kg m²)."), Kind::kNumber}),
       &P::wheel_inertia},
      {Positive({"plant.body_mass", QT_TRANSLATE_NOOP("OptionSchema", "Body mass"), "kg",
        QT_TRANSLATE_NOOP("OptionSchema", "m_AW, the body with the wheels' masses (SPEC.md 3.3: 12.2 kg)."), Kind::kNumber}),
       &P::body_mass},
      {Positive({"plant.body_com_height", QT_TRANSLATE_NOOP("OptionSchema", "Body centre-of-mass height"), "m",
        QT_TRANSLATE_NOOP("OptionSchema", "l, the body's centre of mass above the ball centre (SPEC.md 3.3: 0.339 m)."), Kind::kNumber}),
       &P::body_com_height},
      {Positive({"plant.body_inertia_x", QT_TRANSLATE_NOOP("OptionSchema", "Body inertia x"), "kg m²",
        QT_TRANSLATE_NOOP("OptionSchema", "Theta_x about the ball centre, body axes (SPEC.md 3.3: 2.026 kg m²)."), Kind::kNumber}),
       &P::body_inertia_x},
      {Positive({"plant.body_inertia_y", QT_TRANSLATE_NOOP("OptionSchema", "Body inertia y"), "kg m²",
        QT_TRANSLATE_NOOP("OptionSchema", "Theta_y about the ball centre (SPEC.md 3.3: 2.025 kg m²)."), Kind::kNumber}),
       &P::body_inertia_y},
      {Positive({"plant.body_inertia_z", QT_TRANSLATE_NOOP("OptionSchema", "Body inertia z"), "kg m²",
        QT_TRANSLATE_NOOP("OptionSchema", "Theta_z, the yaw inertia (SPEC.md 3.3: 0.092 kg m²)."), Kind::kNumber}),
       &P::body_inertia_z},
      {Positive({"plant.wheel_zenith", QT_TRANSLATE_NOOP("OptionSchema", "Wheel zenith angle"), "rad",
        QT_TRANSLATE_NOOP("OptionSchema", "alpha, the omniwheels' contact points from the ball's top (SPEC.md 3.3: 45 deg = 0.7854 rad)."), Kind::kNumber}),
       &P::wheel_zenith},
      {{"plant.gravity", QT_TRANSLATE_NOOP("OptionSchema", "Gravity"), "m/s²",
        QT_TRANSLATE_NOOP("OptionSchema", "g (9.81 m/s²)."), Kind::kNumber, 0},
       &P::gravity},
      {Positive({"plant.dt", QT_TRANSLATE_NOOP("OptionSchema", "Time step"), "s",
        QT_TRANSLATE_NOOP("OptionSchema", "Sampling time of the RK4 integration, the torques held over a step (thesis 5.4: 0.01 s)."), Kind::kNumber}),
       &P::dt},
      {Positive({"plant.max_tilt", QT_TRANSLATE_NOOP("OptionSchema", "Tilt limit"), "rad",
        QT_TRANSLATE_NOOP("OptionSchema", "|phi_x| or |phi_y| beyond this is a failure (thesis eq. 5.19: 20 deg = 0.349 rad)."), Kind::kNumber}),
       &P::max_tilt},
      {{"plant.initial_phi_x", QT_TRANSLATE_NOOP("OptionSchema", "Initial roll"), "rad",
        QT_TRANSLATE_NOOP("OptionSchema", "The centre of phi_x's initial distribution (0: upright)."), Kind::kNumber},
       &P::initial_phi_x},
      {{"plant.initial_phi_y", QT_TRANSLATE_NOOP("OptionSchema", "Initial pitch"), "rad",
        QT_TRANSLATE_NOOP("OptionSchema", "The centre of phi_y's initial distribution (0: upright)."), Kind::kNumber},
       &P::initial_phi_y},
      {{"plant.initial_tilt_half_width", QT_TRANSLATE_NOOP("OptionSchema", "Initial tilt spread"), "rad",
        QT_TRANSLATE_NOOP("OptionSchema", "phi_x, phi_y ~ U(-w, w) at the start of an episode (5 deg = 0.0873 rad), the body at rest."), Kind::kNumber, 0},
       &P::initial_tilt_half_width},
      {{"plant.initial_yaw_half_width", QT_TRANSLATE_NOOP("OptionSchema", "Initial yaw spread"), "rad",
        QT_TRANSLATE_NOOP("OptionSchema", "phi_z ~ U(-w, w) (0: the body starts facing x)."), Kind::kNumber, 0},
       &P::initial_yaw_half_width},
  };
  return fields;
}

TaskDefaults MakeTaskDefaults() {
  TaskDefaults defaults;
  // Thesis 5.4 (SPEC.md 7): Q on (phi_x, phi_x_dot, phi_y, phi_y_dot, phi_z, phi_z_dot,
  // theta_x, theta_x_dot, theta_y, theta_y_dot), the plant's order, which pairs each angle with
  // its rate as the printed diagonal does; C = 0.001 for each motor torque.
  Eigen::VectorXd q(Ballbot::kStateDim);
  q << 1000.0, 50.0, 100.0, 50.0, 20.0, 10.0, 20.0, 10.0, 20.0, 10.0;
  defaults.Q = q.asDiagonal();
  defaults.C = 0.001 * Eigen::MatrixXd::Identity(Ballbot::kActionDim, Ballbot::kActionDim);
  defaults.region = {{"phi_x", -kTiltLimit, kTiltLimit}, {"phi_y", -kTiltLimit, kTiltLimit}};
  // The thesis uses no absolute reward here; weights in the cart-pole's proportions on the
  // tilts and their rates, so that the reward type is usable on this plant too.
  defaults.absolute_region = defaults.region;
  defaults.state_weights = {3.0, 0.85, 3.0, 0.85, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  defaults.action_weights = {0.1, 0.1, 0.1};
  return defaults;
}

class BallbotType final : public internal::NumberFieldPlantType<P> {
 public:
  BallbotType() : NumberFieldPlantType(Fields()) {}
  const char* name() const override { return "ballbot"; }
  TypeLabel label() const override {
    return {QT_TRANSLATE_NOOP("OptionSchema", "Ballbot"),
            QT_TRANSLATE_NOOP("OptionSchema",
                              "A body balancing on a ball driven by three omniwheels, 3D, "
                              "thesis 5.4 (ETH Rezero parameters, SPEC.md 3.3).")};
  }
  PlantDimensions Dimensions(const PlantSpec&) const override {
    return {Ballbot::kStateDim, Ballbot::kActionDim};
  }
  std::unique_ptr<Plant> Make(const PlantSpec& spec) const override {
    return std::make_unique<Ballbot>(spec.As<P>());
  }
  const TaskDefaults* task_defaults() const override {
    static const TaskDefaults defaults = MakeTaskDefaults();
    return &defaults;
  }
  std::optional<Eigen::MatrixXd> DefaultProposalCov(const PolicyType& policy) const override {
    // The thesis gives no Sigma_q for its 30 gains (adaptive MCMC learns one after the pre-run).
    // The LQR gain of the linearisation with the thesis' Q and C has entries of 80-170 N m/rad
    // on the tilts, 20-40 N m s/rad on their rates and 3-7 on the rest (the ball's angles and
    // the yaw); steps of sd 3, 1 and 0.3 (variances 9, 1, 0.1) move each gain by a few per cent
    // of that scale, for every motor's row (theta = K row-major, 3 x 10).
    if (&policy != &LinearGaussianPolicyType()) return std::nullopt;
    Eigen::VectorXd row(Ballbot::kStateDim);
    row << 9.0, 1.0, 9.0, 1.0, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1;
    Eigen::VectorXd diagonal(Ballbot::kActionDim * Ballbot::kStateDim);
    for (int motor = 0; motor < Ballbot::kActionDim; ++motor) {
      diagonal.segment(motor * Ballbot::kStateDim, Ballbot::kStateDim) = row;
    }
    return Eigen::MatrixXd(diagonal.asDiagonal());
  }
};

}  // namespace

const PlantType& BallbotPlantType() {
  static const BallbotType type;
  return type;
}

}  // namespace bps
