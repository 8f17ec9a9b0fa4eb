#pragma once
/// The cart-pole of thesis 5.2.1 with the corrected equations of SPEC.md 3.1.
///
/// State s = (phi, phi_dot, p, p_dot): pole angle from upright (rad, phi > 0 leans toward +p),
/// its rate (rad/s), cart position (m), cart velocity (m/s). Action a = horizontal force on the
/// cart (N). With F = a - b p_dot and D = 4 (M + m) - 3 m cos^2(phi):
///
///   phi_dd = ( -3 m l phi_dot^2 sin(phi) cos(phi) + 6 (M + m) g sin(phi) - 6 F cos(phi) ) / (l D)
///   p_dd   = (  2 m l phi_dot^2 sin(phi) - 3 m g sin(phi) cos(phi) + 4 F ) / D
///
/// (The printed eq. (5.10) mixes angle conventions, prints cos for cos^2 and puts the friction on
/// phi_dot although its unit N s/m is a cart friction; SPEC.md 3.1.) Fixed-step RK4 at dt.

#include <array>

#include "rollout/plant.h"

namespace bps {

struct CartPoleParameters {
  double pole_mass = 0.5;       ///< m (kg), table 5.2
  double cart_mass = 0.5;       ///< M (kg), table 5.2
  double pole_length = 0.6;     ///< l (m), full length of a uniform rod, table 5.2
  double cart_friction = 0.1;   ///< b (N s/m), viscous, on the cart velocity
  double gravity = 9.81;        ///< g (m/s^2)
  double dt = 0.01;             ///< sampling time (s)
  /// Initial-state distribution eta (the thesis says only "a given random state"): phi and p
  /// uniform in +-these half-widths, velocities zero.
  double initial_phi_half_width = 0.17453292519943295;  ///< rad (10 deg)
  double initial_p_half_width = 0.5;                     ///< m
  double initial_phi_dot_half_width = 0.0;               ///< rad/s
  double initial_p_dot_half_width = 0.0;                 ///< m/s
};

/// Products of the parameters that the equations use, computed once (the plant steps ~1e7
/// times a second, so every multiply counts).
struct CartPoleCoefficients {
  double four_total_mass = 0.0;   ///< 4 (M + m)
  double three_m = 0.0;           ///< 3 m
  double three_m_l = 0.0;         ///< 3 m l
  double six_total_mass_g = 0.0;  ///< 6 (M + m) g
  double two_m_l = 0.0;           ///< 2 m l
  double three_m_g = 0.0;         ///< 3 m g
  double inverse_l = 0.0;         ///< 1 / l
  double b = 0.0;                 ///< cart friction
};

class CartPole final : public Plant {
 public:
  enum StateIndex { kPhi = 0, kPhiDot = 1, kP = 2, kPDot = 3 };
  static constexpr int kStateDim = 4;
  using State = std::array<double, kStateDim>;

  explicit CartPole(const CartPoleParameters& parameters = {});

  int state_dim() const override { return kStateDim; }
  int action_dim() const override { return 1; }
  double dt() const override { return parameters_.dt; }
  std::vector<std::string> state_names() const override;
  std::vector<std::string> action_names() const override { return {"a"}; }
  /// "rad", "rad/s", "m", "m/s".
  std::vector<std::string> state_units() const override;
  /// "N".
  std::vector<std::string> action_units() const override { return {"N"}; }
  /// Thesis 5.2: the IAE of phi, p and a (table 5.3, also summed as phi+p+a); a test run is
  /// balanced when it runs the whole horizon with |phi| <= 12 deg (SPEC.md 5); the interval
  /// region is |phi| <= 12 deg, |p| <= 1.5 m.
  PlantTask task() const override;
  /// (phi = 10 deg, 0, 0, 0): the start of the thesis' 5.2 figures.
  void TestRunInitialState(double* s) const override;

  bool Step(const double* s, const double* a, double* s_next, Rng& rng) const override;
  void StepBatch(const double* s, const double* a, int count, double* s_next,
                 Rng& rng) const override;
  void SampleInitialState(double* s, Rng& rng) const override;
  /// One normal per state component, each mapped to its uniform half-width by the normal CDF.
  int initial_state_normals() const override { return kStateDim; }
  void InitialStateFromNormals(const double* z, double* s) const override;
  bool IsFailure(const double* s) const override;
  void IsFailureBatch(const double* s, int count, char* failed) const override;

  /// ds/dt at state s under force a (the equations above).
  State Derivative(const State& s, double a) const;
  /// Mechanical energy T + V (J), V measured from the cart's rail: T = 1/2 (M+m) p_dot^2 +
  /// 1/2 m l cos(phi) p_dot phi_dot + m l^2 phi_dot^2 / 6, V = m g (l/2) cos(phi). Its rate is
  /// (a - b p_dot) p_dot.
  double Energy(const State& s) const;

  const CartPoleParameters& parameters() const { return parameters_; }

 private:
  CartPoleParameters parameters_;
  CartPoleCoefficients coefficients_;
};

}  // namespace bps
