#pragma once
/// The pantograph of thesis 5.3.2 and chapter 6 (SPEC.md 3.2): a planar five-bar manipulator in
/// the horizontal plane, its two motors controlled at 1 kHz to track a 20 mm circle about cw.
///
/// State (9): s = (e_x, e_y, e_x_dot, e_y_dot, q1, q2, q1_dot, q2_dot, t): the tracking error,
/// reference minus actual end effector (m, m/s), the motor joint angles and rates (rad, rad/s;
/// five_bar_kinematics.h for the convention), and time (s).
/// Action (2): the task-space command a = (a_x, a_y).
///  - kComputedTorque (the linearising feedback of chapter 6): a is the commanded feedback
///    acceleration (m/s^2) and the plant applies
///        tau = M_m(q) J^-1 (x_ref_dd + a - J_dot q_dot) + c_m(q, q_dot) + b_m q_dot,
///    M_m, c_m, b_m the controller's model (the exact plant unless the model_* scales say not;
///    with the exact model e_dd + a = 0 up to the sample-and-hold, so a = Kp e + Kd e_dot gives
///    e_dd + Kd e_dot + Kp e = 0).
///  - kPlainPd: a is a task force (N) and tau = J^T a (what a user without a model would run).
/// Either way tau is computed once from the sampled state at the start of the step (a 1 kHz
/// digital controller, zero-order hold), saturated per motor at +-torque_limit, and held over
/// the RK4 step of
///
///     M_a(q) q_dd + c(q, q_dot) = tau - b q_dot      (pantograph_dynamics.h).
///
/// Masses and motor data are not in the thesis (SPEC.md 3.2 asks for plausible values): see
/// PantographParameters. A run starts at rest at the IK of Reference(0); with the default radius
/// ramp that is cw, where the thesis homes the robot before every iteration (circle_reference.h).
/// Failure: a non-finite state, the end effector outside the workspace box, or a configuration
/// within singularity_margin of a singularity (FiveBarConditionSine), which the box keeps far
/// away for the default geometry.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "plants/pantograph/circle_reference.h"
#include "plants/pantograph/five_bar_kinematics.h"
#include "plants/pantograph/pantograph_dynamics.h"
#include "rollout/plant.h"

namespace bps {

enum class PantographControlLaw { kComputedTorque, kPlainPd };

/// Every physical constant of the simulated robot. The links are modelled as uniform bars
/// (centre of mass at mid-length, inertia m l^2 / 12 about it).
struct PantographParameters {
  /// Thesis 5.3.2: l1 = l2 = l3 = l4 = 225.14 mm, the base length neglected.
  FiveBarGeometry geometry;
  /// Proximal links: aluminium bars 225 x 20 x 8 mm (2.7 g/cm^3: 0.097 kg), kg.
  double proximal_mass_left = 0.10;
  double proximal_mass_right = 0.10;
  /// Distal links: lighter aluminium bars 225 x 15 x 6 mm (0.055 kg) plus bearings, kg.
  double distal_mass_left = 0.06;
  double distal_mass_right = 0.06;
  /// Point mass at Q: the handle and the end-effector bearing, kg.
  double end_effector_mass = 0.02;
  /// Motor rotor and capstan drum reflected to each joint, kg m^2: a 40 mm DC motor rotor of
  /// 1.35e-5 kg m^2 (e.g. Maxon RE 40) through a 10:1 capstan, times 10^2.
  double motor_inertia = 1.35e-3;
  /// Viscous friction at each motor joint (motor and capstan, reflected), N m s/rad. The thesis'
  /// setup is built for low friction (6.1).
  double joint_friction = 0.002;
  /// Largest torque of each motor at its joint, N m (about 0.1 N m at the rotor times 10).
  double torque_limit = 1.0;
  /// Workspace box in absolute coordinates, m: thesis (5.18), -150..150 mm in x and -25..70 mm
  /// in y about cw = (0, 225.14 mm). Leaving it is a failure.
  double workspace_x_min = -0.150;
  double workspace_x_max = 0.150;
  double workspace_y_min = 0.22514 - 0.025;
  double workspace_y_max = 0.22514 + 0.070;
  /// The circle to track (thesis 5.3.2 and 6.3): centre cw (m), radius 20 mm, one revolution
  /// per 2.5 s, counter-clockwise from `reference_phase` (rad), radius ramped in over
  /// `reference_ramp_time` (s; 0 = none) so that the run starts at cw at rest.
  double reference_center_x = 0.0;
  double reference_center_y = 0.22514;
  double reference_radius = 0.02;
  double reference_period = 2.5;
  double reference_ramp_time = 0.5;
  double reference_phase = 0.0;
  /// Failure when FiveBarConditionSine drops below this (0.1: within ~5.7 deg of a singularity),
  /// before J^-1 and the computed torque blow up.
  double singularity_margin = 0.1;
  /// Sampling time (s): 1 kHz, thesis 5.3.3 and 6.3.
  double dt = 0.001;
  PantographControlLaw control_law = PantographControlLaw::kComputedTorque;
  /// The computed-torque controller's model: the plant's masses and inertias times
  /// model_mass_scale, its friction times model_friction_scale (1, 1: the exact model; 0 for
  /// the friction gives the formula of SPEC.md 3.2 without friction compensation).
  double model_mass_scale = 1.0;
  double model_friction_scale = 1.0;

  /// False, with the field's name and the allowed range in *error, for an unusable value
  /// (non-positive lengths or dt, negative masses, an empty box, a reference that leaves the
  /// box or is out of reach, ...); `field_name`, when given, gets the field's name alone
  /// ("dt", "geometry.l1").
  bool IsValid(std::string* error, std::string* field_name = nullptr) const;
  /// The mass properties of the plant (scale 1) or of a model (other scales), for the dynamics.
  FiveBarMassProperties MassProperties(double scale = 1.0) const;
  CircleReference Reference() const;
};

class PantographPlant final : public Plant {
 public:
  enum StateIndex {
    kEx = 0, kEy = 1, kExDot = 2, kEyDot = 3, kQ1 = 4, kQ2 = 5, kQ1Dot = 6, kQ2Dot = 7, kTime = 8
  };
  static constexpr int kStateDim = 9;
  static constexpr int kActionDim = 2;
  /// The indices of OutputSignals().
  enum OutputIndex { kTau1 = 0, kTau2 = 1, kX = 2, kY = 3, kXRef = 4, kYRef = 5 };
  static constexpr int kOutputDim = 6;
  using ReferencePoint = CircleReferencePoint;

  /// The parameters are used as given; check them with PantographParameters::IsValid first
  /// (invalid ones give NaN states or failures, never an exception).
  explicit PantographPlant(PantographParameters parameters = {});

  int state_dim() const override { return kStateDim; }
  int action_dim() const override { return kActionDim; }
  double dt() const override { return parameters_.dt; }
  /// "e_x","e_y","e_x_dot","e_y_dot","q1","q2","q1_dot","q2_dot","t".
  std::vector<std::string> state_names() const override;
  /// "a_x","a_y".
  std::vector<std::string> action_names() const override;
  /// "m", "m", "m/s", "m/s", "rad", "rad", "rad/s", "rad/s", "s".
  std::vector<std::string> state_units() const override;
  /// "m/s^2" (kComputedTorque: a commanded acceleration) or "N" (kPlainPd: a task force).
  std::vector<std::string> action_units() const override;
  /// Thesis 5.3 (table 5.5): the IAE of e_x and e_y; success is running the whole horizon
  /// without a failure; a planar tracking task with error (e_x, e_y) and the path outputs x, y,
  /// x_ref, y_ref.
  PlantTask task() const override;
  /// tau1, tau2 (N m, JointTorque: after saturation), x, y (m, EndEffector: forward kinematics
  /// of q1, q2), x_ref, y_ref (m, Reference(t).position).
  std::vector<SignalInfo> OutputSignals() const override;
  void Outputs(const double* s, const double* a, double* out) const override;

  bool Step(const double* s, const double* a, double* s_next, Rng& rng) const override;
  void StepBatch(const double* s, const double* a, int count, double* s_next,
                 Rng& rng) const override;
  /// The home state, deterministic (the thesis homes before every iteration): at rest at the IK
  /// of Reference(0).position, t = 0, so the error is zero.
  void SampleInitialState(double* s, Rng& rng) const override;
  /// The start is home, deterministic: no normals.
  int initial_state_normals() const override { return 0; }
  void InitialStateFromNormals(const double* z, double* s) const override;
  bool IsFailure(const double* s) const override;
  void IsFailureBatch(const double* s, int count, char* failed) const override;

  const PantographParameters& parameters() const { return parameters_; }
  /// True when the closed-form (parallelogram) dynamics and kinematics are used.
  bool uses_closed_form() const { return parallelogram_; }
  /// The home joint angles (rad), as SampleInitialState uses them.
  Eigen::Vector2d HomeAngles() const { return home_; }

  /// (x, y) of Q at the state's joint angles, m (FK; NaN if it fails).
  Eigen::Vector2d EndEffector(const double* s) const;
  /// J q_dot, m/s.
  Eigen::Vector2d EndEffectorVelocity(const double* s) const;
  ReferencePoint Reference(double t) const { return reference_.Evaluate(t); }
  /// The joint torques (N m) the plant applies at state s for action a (after saturation).
  Eigen::Vector2d JointTorque(const double* s, const double* a) const;
  /// Reduced mass matrix M_a(q) (kg m^2) and Coriolis/centrifugal vector c(q, q_dot) (N m) of
  /// the plant (not of the controller's model).
  Eigen::Matrix2d MassMatrix(double q1, double q2) const;
  Eigen::Vector2d CoriolisVector(double q1, double q2, double q1_dot, double q2_dot) const;
  /// q_dd = M_a^-1 (tau - c - b q_dot), rad/s^2: the plant's equation of motion.
  Eigen::Vector2d JointAcceleration(double q1, double q2, double q1_dot, double q2_dot,
                                    const Eigen::Vector2d& tau) const;
  /// Kinetic energy 1/2 q_dot^T M_a q_dot (J) (horizontal plane: no potential energy). Its rate
  /// is tau . q_dot - b |q_dot|^2.
  double Energy(const double* s) const;
  /// Fills s with the state at joint angles/rates q, q_dot and time t (the error from
  /// Reference(t)).
  void MakeState(double q1, double q2, double q1_dot, double q2_dot, double t, double* s) const;

 private:
  // Q, J and what the closed form reuses, at one configuration (x NaN when FK fails).
  struct Pose {
    Eigen::Vector2d x;
    Eigen::Matrix2d jacobian;
    double cos_difference = 0.0, sin_difference = 0.0;  // of q1 - q2 (parallelogram only)
    double condition = -1.0;                             // FiveBarConditionSine
  };
  Pose PoseAt(double q1, double q2) const;
  Eigen::Vector2d TorqueAt(const double* s, const double* a, const Pose& pose) const;
  // The plant's (model false) or the controller model's (true) M_a and c.
  void Dynamics(bool model, double q1, double q2, double q1_dot, double q2_dot,
                Eigen::Matrix2d* mass, Eigen::Vector2d* coriolis) const;
  void FillState(const Pose& pose, double q1, double q2, double q1_dot, double q2_dot, double t,
                 double* s) const;
  bool FailsAt(const double* s, const Pose& pose) const;

  PantographParameters parameters_;
  CircleReference reference_;
  FiveBarMassProperties plant_mass_, model_mass_;
  ParallelogramDynamics plant_closed_form_, model_closed_form_;
  double model_friction_ = 0.0;
  bool parallelogram_ = false;
  Eigen::Vector2d home_;
};

}  // namespace bps
