#pragma once
/// The PD-type fuzzy logic controller of thesis 5.1 (SPEC.md 4) as a stochastic policy:
/// a = u_theta(e, e_dot) + sigma N(0, 1), theta = (k_e, k_d), the scaling gains on the inputs.
///
/// Inputs: the error e = -s[error_index] and its rate e_dot = -s[rate_index] (reference 0
/// minus the measured state, e.g. phi and phi_dot of the cart-pole; the sign makes a pole
/// leaning toward +p, e < 0, push the cart toward +p). Scaled inputs x = k_e e and y = k_d e_dot
/// saturate at the universes E = pi/2 and D = pi/4. Three triangular membership functions
/// (N, Z, P) per input, uniformly spread over the universe (they sum to 1); nine rules of
/// table 5.1 with singleton consequents C_1 = 10, C_0 = 0, C_-1 = -10 (N);
///
///   e \ e_dot    N      Z      P
///   N           C_1    C_1    C_0
///   Z           C_1    C_0    C_-1
///   P           C_0    C_-1   C_-1
///
/// product inference, centre-of-gravity defuzzification u = sum_r w_r b_r / sum_r w_r.
/// u is odd: u(-e, -e_dot) = -u(e, e_dot).
///
/// Why only +-10 and 0: the thesis (and SPEC.md 4) lists the output singletons -20, -10, 0,
/// 10, 20. Those name the points of the output universe (u_N, u_C-1, u_C0, u_C1, u_P of
/// fig. 5.1); the rule base of table 5.1 uses only the inner three, C_-1, C_0, C_1, so the
/// outer two (+-20) never fire and the output stays within +-consequent (N).
///
/// In closed form, with a = x / E and b = y / D clamped to [-1, 1] (Qiao and Mizumoto's
/// U = A + P k_e e + D k_d e_dot, eq. 5.2, made explicit for this rule base):
///
///   u = -C (a + b - a b)   a >= 0, b >= 0
///   u = -C (a + b + a b)   a <= 0, b <= 0
///   u = -C (a + b)         otherwise (a and b of opposite signs)
///
/// piecewise bilinear, continuous, with kinks on the lines x = 0 and y = 0 (where the active
/// pair of membership functions changes) and at the saturation |x| = E, |y| = D. Near the origin
/// u ~ -C (k_e e / E + k_d e_dot / D): for the cart-pole, u ~ (C / E) k_e phi + (C / D) k_d
/// phi_dot, which balances the pole when (C / E) k_e > (M + m) g, i.e. k_e > 1.54 with the
/// defaults. It does not hold the cart: with cart friction b > 0 the linearised closed loop
/// always keeps one slow unstable mode, rate about b g / (K_p - (M + m) g) with K_p = C k_e / E
/// (0.1 /s at k_e = 3), in which the pole leans slightly and the cart accelerates away; a 10 s
/// run from 5 deg at (k_e, k_d) = (3, 0.5) ends under 1 deg with the cart 8.5 m away.
///
/// Derivatives du/dk_e = du/dx * e and du/dk_d = du/dy * e_dot are analytic. At a kink the
/// derivative in x (and likewise y) is the one-sided derivative toward increasing x: x in
/// [0, E) uses the Z-P cell and x in [-E, 0) the N-Z cell; for x >= E or x < -E the input is
/// saturated and du/dx = 0.

#include "rollout/policy.h"

namespace bps {

struct FuzzyPdParameters {
  int state_dim = 4;           ///< of the plant
  int action_dim = 1;          ///< must be 1
  int error_index = 0;         ///< state component whose negative is e (cart-pole: phi)
  int rate_index = 1;          ///< state component whose negative is e_dot (phi_dot)
  double sigma = 2.0;          ///< exploration noise sd on the output (thesis 5.1: 2)
  double error_universe = 1.5707963267948966;  ///< E (rad), pi/2
  double rate_universe = 0.7853981633974483;   ///< D (rad/s), pi/4
  double consequent = 10.0;    ///< |C_1| = |C_-1| (N); C_0 = 0
};

class FuzzyPdPolicy final : public Policy {
 public:
  /// Throws std::invalid_argument, naming the field and the allowed range, unless state_dim >=
  /// 1, 0 <= error_index, rate_index < state_dim, action_dim == 1, sigma finite and > 0, both
  /// universes finite and > 0, consequent finite.
  explicit FuzzyPdPolicy(const FuzzyPdParameters& parameters);

  int parameter_dim() const override { return 2; }
  int state_dim() const override { return parameters_.state_dim; }
  int action_dim() const override { return 1; }
  std::vector<std::string> parameter_names() const override { return {"k_e", "k_d"}; }
  /// k_e scales the error into the universe E (rad), k_d the rate into D (rad/s):
  /// UnitRatio("rad", unit of the error state) and UnitRatio("rad/s", unit of the rate state),
  /// both "" (pure numbers) for the cart-pole's phi and phi_dot. The output's unit (N) is the
  /// consequents', not the gains'.
  std::vector<std::string> parameter_units(
      const std::vector<std::string>& state_units,
      const std::vector<std::string>& action_units) const override;
  double noise_sd() const override { return parameters_.sigma; }

  void Mean(const double* theta, const double* s, double* a_mean) const override;
  void MeanBatch(const double* theta, const double* s, int count, double* a_mean) const override;
  void SampleAction(const double* theta, const double* s, double* a, Rng& rng,
                    bool noise_free = false) const override;
  /// grad += (a - u) / sigma^2 * (du/dk_e, du/dk_d).
  void AccumulateGradLogDensity(const double* theta, const double* s, const double* a,
                                double* grad) const override;

  /// The controller output u and its partial derivatives du/dk_e, du/dk_d at (e, e_dot).
  double Output(double k_e, double k_d, double e, double e_dot, double* du_dk_e = nullptr,
                double* du_dk_d = nullptr) const;

  const FuzzyPdParameters& parameters() const { return parameters_; }

 private:
  FuzzyPdParameters parameters_;
};

}  // namespace bps
