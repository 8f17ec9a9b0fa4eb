#pragma once
/// The 3D ballbot of thesis 5.4 (SPEC.md 3.3): a body balancing on a ball that three omniwheels
/// drive, with the ETH Rezero parameters (Fankhauser and Gwerder 2010).
///
/// State (10), angle and rate in pairs in the order of the thesis' Q = diag(1000, 50, 100, 50,
/// 20, 10, 20, 10, 20, 10):
///   s = (phi_x, phi_x_dot, phi_y, phi_y_dot, phi_z, phi_z_dot,
///        theta_x, theta_x_dot, theta_y, theta_y_dot)
///  - phi_x, phi_y, phi_z: the body's roll, pitch and yaw (rad), R = Rz(phi_z) Ry(phi_y) Rx(phi_x);
///    phi_x > 0 leans the body's top towards -y, phi_y > 0 towards +x;
///  - theta_x, theta_y: the ball's rolling angles about world x and y (rad); the ball centre sits
///    at (r_K theta_y, -r_K theta_x), so the ball rolls under a leaning body when theta follows
///    phi. Rates in rad/s.
/// Action (3): the motor torques tau_1..tau_3 (N m) between the body and omniwheels 1-3, at
/// azimuths 0, 120 and 240 deg about the body's z axis, zenith angle alpha on the ball.
///
/// Equations: M(q) q_dd = J_psi(q)^T tau - h(q, q_dot) with q = (phi_x, phi_y, phi_z, theta_x,
/// theta_y), derived from the Lagrangian by generate_ballbot_equations.py (its docstring states
/// the model and its assumptions: rolling without slip, no ball spin about the vertical, only
/// the wheels' axial inertia beyond the body's) and solved by a 5 x 5 Cholesky factorisation
/// each evaluation. Fixed-step RK4 at dt with the torques held over the step. Linearised at
/// upright, phi_x_dd = 37.49 phi_x and theta_x_dd = -72.21 phi_x, the reference of SPEC.md 3.3.
///
/// Failure: a non-finite state, or |phi_x| or |phi_y| beyond max_tilt (20 deg, thesis eq. 5.19).

#include <array>
#include <string>
#include <vector>

#include "rollout/plant.h"

namespace bps {

/// Every physical constant, SI units; the defaults are the ETH Rezero's (SPEC.md 3.3).
struct BallbotParameters {
  double ball_radius = 0.125;       ///< r_K (m)
  double ball_mass = 2.29;          ///< m_K (kg)
  double ball_inertia = 0.0239;     ///< Theta_K (kg m^2), about its centre
  double wheel_radius = 0.06;       ///< r_W (m), omniwheel
  double wheel_inertia = 0.00315;   ///< Theta_W (kg m^2): one omniwheel plus motor, about its axle
  double body_mass = 12.2;          ///< m_AW (kg): body with the wheels' masses
  double body_com_height = 0.339;   ///< l (m): the body's centre of mass above the ball centre
  /// Theta_x, Theta_y, Theta_z (kg m^2): the body's inertias about the ball centre, body axes.
  double body_inertia_x = 2.026;
  double body_inertia_y = 2.025;
  double body_inertia_z = 0.092;
  double wheel_zenith = 0.7853981633974483;  ///< alpha (rad): contact points 45 deg from the top
  double gravity = 9.81;            ///< g (m/s^2)
  double dt = 0.01;                 ///< sampling time (s), thesis 5.4
  double max_tilt = 0.3490658503988659;  ///< |phi_x|, |phi_y| beyond this fail (rad, 20 deg)
  /// Initial-state distribution eta: phi_x, phi_y uniform in initial_phi_x, initial_phi_y
  /// +-initial_tilt_half_width (rad; by default +-5 deg about upright), phi_z uniform in
  /// +-initial_yaw_half_width, everything else zero (the ball at the origin, at rest). A half
  /// width of 0 with a nonzero centre starts every episode from the same tilt.
  double initial_phi_x = 0.0;
  double initial_phi_y = 0.0;
  double initial_tilt_half_width = 0.08726646259971647;
  double initial_yaw_half_width = 0.0;
};

/// The parameter names the generated equations use (ballbot_equations.inc).
struct BallbotConstants {
  double r_k, m_k, inertia_k, r_w, inertia_w, m_b, l, inertia_x, inertia_y, inertia_z, g;
  double sin_a, cos_a;
};

class Ballbot final : public Plant {
 public:
  enum StateIndex {
    kPhiX = 0, kPhiXDot = 1, kPhiY = 2, kPhiYDot = 3, kPhiZ = 4, kPhiZDot = 5,
    kThetaX = 6, kThetaXDot = 7, kThetaY = 8, kThetaYDot = 9
  };
  static constexpr int kStateDim = 10;
  static constexpr int kActionDim = 3;
  using State = std::array<double, kStateDim>;
  using Torques = std::array<double, kActionDim>;

  explicit Ballbot(const BallbotParameters& parameters = {});

  int state_dim() const override { return kStateDim; }
  int action_dim() const override { return kActionDim; }
  double dt() const override { return parameters_.dt; }
  std::vector<std::string> state_names() const override;
  std::vector<std::string> action_names() const override { return {"tau_1", "tau_2", "tau_3"}; }
  std::vector<std::string> state_units() const override;
  std::vector<std::string> action_units() const override { return {"N m", "N m", "N m"}; }
  /// Reports the IAE of the tilts phi_x, phi_y and the torques; a test run succeeds when it
  /// keeps both tilts within max_tilt for the whole horizon; the region is the same box.
  PlantTask task() const override;
  /// A 5 deg tilt towards the diagonal (phi_x = phi_y = 5 deg / sqrt 2), at rest.
  void TestRunInitialState(double* s) const override;
  /// x_ball, y_ball (m): the ball centre; tilt (rad): the body axis' angle from the vertical,
  /// acos(cos phi_x cos phi_y).
  std::vector<SignalInfo> OutputSignals() const override;
  void Outputs(const double* s, const double* a, double* out) const override;

  bool Step(const double* s, const double* a, double* s_next, Rng& rng) const override;
  void StepBatch(const double* s, const double* a, int count, double* s_next,
                 Rng& rng) const override;
  void SampleInitialState(double* s, Rng& rng) const override;
  /// Three normals (the two tilts and the yaw), mapped to their uniform half-widths by the
  /// normal CDF.
  int initial_state_normals() const override { return 3; }
  void InitialStateFromNormals(const double* z, double* s) const override;
  bool IsFailure(const double* s) const override;
  void IsFailureBatch(const double* s, int count, char* failed) const override;

  /// ds/dt at state s under torques tau.
  State Derivative(const State& s, const Torques& tau) const;
  /// Mechanical energy T + V (J), V = m_AW g l cos(phi_x) cos(phi_y). Its rate is the motors'
  /// power tau . psi_dot.
  double Energy(const State& s) const;
  /// psi_dot (rad/s): each omniwheel's rate relative to the body. Zero when ball and body turn
  /// together, whatever the torques (the power test).
  Torques WheelRates(const State& s) const;

  const BallbotParameters& parameters() const { return parameters_; }

 private:
  BallbotParameters parameters_;
  std::vector<double> coefficients_;  // k[] of the generated equations
};

}  // namespace bps
