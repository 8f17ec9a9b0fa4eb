#include "plants/cart_pole.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "math/vector_sincos.h"

namespace bps {

namespace {

// The equations of motion of the header comment, for the scalar path.
inline CartPole::State CartPoleDerivative(const CartPoleCoefficients& c,
                                          const CartPole::State& s, double a) {
  const double sin_phi = std::sin(s[CartPole::kPhi]);
  const double cos_phi = std::cos(s[CartPole::kPhi]);
  const double phi_dot_sq = s[CartPole::kPhiDot] * s[CartPole::kPhiDot];
  const double force = a - c.b * s[CartPole::kPDot];
  // 1 / D with D = 4 (M + m) - 3 m cos^2(phi) >= 4 M + m > 0: never singular.
  const double inverse_d = 1.0 / (c.four_total_mass - c.three_m * cos_phi * cos_phi);
  const double phi_dd = (-c.three_m_l * phi_dot_sq * sin_phi * cos_phi +
                         c.six_total_mass_g * sin_phi - 6.0 * force * cos_phi) *
                        inverse_d * c.inverse_l;
  const double p_dd =
      (c.two_m_l * phi_dot_sq * sin_phi - c.three_m_g * sin_phi * cos_phi + 4.0 * force) *
      inverse_d;
  return {s[CartPole::kPhiDot], phi_dd, s[CartPole::kPDot], p_dd};
}

// Particles advanced together by StepBatch, structure-of-arrays so that every loop over the
// lanes vectorises (8 = two AVX2 registers of doubles).
constexpr int kLanes = 8;

struct LaneState {
  double phi[kLanes], phi_dot[kLanes], p[kLanes], p_dot[kLanes];
};

// The derivative of every lane: the equations of CartPoleDerivative, with VectorSinCos.
inline void DerivativeLanes(const CartPoleCoefficients& c, const double* force,
                            const LaneState& y, LaneState& dy) {
  for (int i = 0; i < kLanes; ++i) {
    double sin_phi, cos_phi;
    VectorSinCos(y.phi[i], sin_phi, cos_phi);
    const double phi_dot_sq = y.phi_dot[i] * y.phi_dot[i];
    const double f = force[i] - c.b * y.p_dot[i];
    const double inverse_d = 1.0 / (c.four_total_mass - c.three_m * cos_phi * cos_phi);
    dy.phi[i] = y.phi_dot[i];
    dy.phi_dot[i] = (-c.three_m_l * phi_dot_sq * sin_phi * cos_phi +
                     c.six_total_mass_g * sin_phi - 6.0 * f * cos_phi) *
                    inverse_d * c.inverse_l;
    dy.p[i] = y.p_dot[i];
    dy.p_dot[i] = (c.two_m_l * phi_dot_sq * sin_phi - c.three_m_g * sin_phi * cos_phi +
                   4.0 * f) *
                  inverse_d;
  }
}

// y = x + scale * k, lane by lane and component by component.
inline void AddScaled(const LaneState& x, double scale, const LaneState& k, LaneState& y) {
  for (int i = 0; i < kLanes; ++i) {
    y.phi[i] = x.phi[i] + scale * k.phi[i];
    y.phi_dot[i] = x.phi_dot[i] + scale * k.phi_dot[i];
    y.p[i] = x.p[i] + scale * k.p[i];
    y.p_dot[i] = x.p_dot[i] + scale * k.p_dot[i];
  }
}

// One RK4 step of every lane, in place. Compiled twice, for AVX2 and for the baseline, and
// chosen at load time by the CPU (GCC's target_clones), so the binary runs everywhere.
__attribute__((target_clones("avx2", "default")))
void Rk4Lanes(const CartPoleCoefficients& c, double h, const double* force, LaneState& x) {
  LaneState k1, k2, k3, k4, y;
  DerivativeLanes(c, force, x, k1);
  AddScaled(x, 0.5 * h, k1, y);
  DerivativeLanes(c, force, y, k2);
  AddScaled(x, 0.5 * h, k2, y);
  DerivativeLanes(c, force, y, k3);
  AddScaled(x, h, k3, y);
  DerivativeLanes(c, force, y, k4);
  const double sixth = h / 6.0;
  for (int i = 0; i < kLanes; ++i) {
    x.phi[i] += sixth * (k1.phi[i] + 2.0 * (k2.phi[i] + k3.phi[i]) + k4.phi[i]);
    x.phi_dot[i] += sixth * (k1.phi_dot[i] + 2.0 * (k2.phi_dot[i] + k3.phi_dot[i]) + k4.phi_dot[i]);
    x.p[i] += sixth * (k1.p[i] + 2.0 * (k2.p[i] + k3.p[i]) + k4.p[i]);
    x.p_dot[i] += sixth * (k1.p_dot[i] + 2.0 * (k2.p_dot[i] + k3.p_dot[i]) + k4.p_dot[i]);
  }
}

}  // namespace

CartPole::CartPole(const CartPoleParameters& parameters) : parameters_(parameters) {
  const double m = parameters_.pole_mass;
  const double total_mass = parameters_.cart_mass + m;
  const double l = parameters_.pole_length;
  const double g = parameters_.gravity;
  coefficients_ = {4.0 * total_mass, 3.0 * m,     3.0 * m * l, 6.0 * total_mass * g,
                   2.0 * m * l,      3.0 * m * g, 1.0 / l,     parameters_.cart_friction};
}

bool CartPole::IsFailure(const double* s) const {
  // Four independent tests combined without short-circuit branches (this runs every step).
  return !(std::isfinite(s[0]) & std::isfinite(s[1]) & std::isfinite(s[2]) &
           std::isfinite(s[3]));
}

std::vector<std::string> CartPole::state_names() const {
  return {"phi", "phi_dot", "p", "p_dot"};
}

std::vector<std::string> CartPole::state_units() const { return {"rad", "rad/s", "m", "m/s"}; }

PlantTask CartPole::task() const {
  // The two 12 deg bounds are spelt as they were before the task moved here, (12 (pi / 180))
  // for the test run and (12 pi) / 180 for the region: they differ in the last bit, and the
  // pinned outputs of bps compare and bps simulate must not move.
  constexpr double kDegree = 3.14159265358979323846 / 180.0;
  PlantTask task;
  task.reported_signals = {"phi", "p", "a"};
  task.success_bounds = {{kPhi, 12.0 * kDegree}};
  task.region_bounds = {{kPhi, 12.0 * std::numbers::pi / 180.0}, {kP, 1.5}};
  task.region_text = "|phi| <= 12 deg and |p| <= 1.5 m";
  task.combined_signals = {"phi", "p", "a"};
  return task;
}

void CartPole::TestRunInitialState(double* s) const {
  constexpr double kDegree = 3.14159265358979323846 / 180.0;
  s[kPhi] = 10.0 * kDegree;
  s[kPhiDot] = 0.0;
  s[kP] = 0.0;
  s[kPDot] = 0.0;
}

CartPole::State CartPole::Derivative(const State& s, double a) const {
  return CartPoleDerivative(coefficients_, s, a);
}

bool CartPole::Step(const double* s, const double* a, double* s_next, Rng&) const {
  // Classical RK4, unrolled into scalars with the derivative inlined into all four stages:
  // this is the hot path of every rollout, and it runs about 1.5 times faster than the same
  // step through odeint's runge_kutta4 or through State arrays (measured with `bps bench`).
  const CartPoleCoefficients& c = coefficients_;
  const double h = parameters_.dt;
  const double force = a[0];
  const double phi = s[kPhi], phi_dot = s[kPhiDot], p = s[kP], p_dot = s[kPDot];
  // Angular and cart accelerations at (angle, angle rate, cart velocity).
  auto accelerations = [&c, force](double angle, double rate, double velocity, double& angle_dd,
                                   double& velocity_dd) {
    const double sin_phi = std::sin(angle);
    const double cos_phi = std::cos(angle);
    const double rate_sq = rate * rate;
    const double f = force - c.b * velocity;
    const double inverse_d = 1.0 / (c.four_total_mass - c.three_m * cos_phi * cos_phi);
    angle_dd = (-c.three_m_l * rate_sq * sin_phi * cos_phi + c.six_total_mass_g * sin_phi -
                6.0 * f * cos_phi) *
               inverse_d * c.inverse_l;
    velocity_dd =
        (c.two_m_l * rate_sq * sin_phi - c.three_m_g * sin_phi * cos_phi + 4.0 * f) * inverse_d;
  };
  double phi_dd1, p_dd1, phi_dd2, p_dd2, phi_dd3, p_dd3, phi_dd4, p_dd4;
  accelerations(phi, phi_dot, p_dot, phi_dd1, p_dd1);
  const double phi_dot1 = phi_dot, p_dot1 = p_dot;
  const double phi_dot2 = phi_dot + 0.5 * h * phi_dd1, p_dot2 = p_dot + 0.5 * h * p_dd1;
  accelerations(phi + 0.5 * h * phi_dot1, phi_dot2, p_dot2, phi_dd2, p_dd2);
  const double phi_dot3 = phi_dot + 0.5 * h * phi_dd2, p_dot3 = p_dot + 0.5 * h * p_dd2;
  accelerations(phi + 0.5 * h * phi_dot2, phi_dot3, p_dot3, phi_dd3, p_dd3);
  const double phi_dot4 = phi_dot + h * phi_dd3, p_dot4 = p_dot + h * p_dd3;
  accelerations(phi + h * phi_dot3, phi_dot4, p_dot4, phi_dd4, p_dd4);
  const double sixth = h / 6.0;
  const double next_phi = phi + sixth * (phi_dot1 + 2.0 * (phi_dot2 + phi_dot3) + phi_dot4);
  const double next_phi_dot = phi_dot + sixth * (phi_dd1 + 2.0 * (phi_dd2 + phi_dd3) + phi_dd4);
  const double next_p = p + sixth * (p_dot1 + 2.0 * (p_dot2 + p_dot3) + p_dot4);
  const double next_p_dot = p_dot + sixth * (p_dd1 + 2.0 * (p_dd2 + p_dd3) + p_dd4);
  s_next[kPhi] = next_phi;
  s_next[kPhiDot] = next_phi_dot;
  s_next[kP] = next_p;
  s_next[kPDot] = next_p_dot;
  // IsFailure(s_next), on the values still in registers.
  return std::isfinite(next_phi) & std::isfinite(next_phi_dot) & std::isfinite(next_p) &
         std::isfinite(next_p_dot);
}

void CartPole::StepBatch(const double* s, const double* a, int count, double* s_next,
                         Rng& rng) const {
  for (int start = 0; start < count; start += kLanes) {
    const int lanes = std::min(kLanes, count - start);
    LaneState x;
    double force[kLanes];
    double largest_angle = 0.0;
    // Short chunks are padded with copies of their last particle; the padding is not written.
    for (int i = 0; i < kLanes; ++i) {
      const int particle = start + std::min(i, lanes - 1);
      x.phi[i] = s[kPhi * count + particle];
      x.phi_dot[i] = s[kPhiDot * count + particle];
      x.p[i] = s[kP * count + particle];
      x.p_dot[i] = s[kPDot * count + particle];
      force[i] = a[particle];
      largest_angle = std::max(largest_angle, std::abs(x.phi[i]));
    }
    if (largest_angle <= kVectorSinCosMaxArgument) {
      Rk4Lanes(coefficients_, parameters_.dt, force, x);
    } else {
      // A pole spun round more than ~16,000 times: the vector sine would lose accuracy, so
      // take the library's (this only happens on the way to a divergence).
      for (int i = 0; i < lanes; ++i) {
        const double one_s[kStateDim] = {x.phi[i], x.phi_dot[i], x.p[i], x.p_dot[i]};
        double one_next[kStateDim];
        Step(one_s, force + i, one_next, rng);
        x.phi[i] = one_next[kPhi];
        x.phi_dot[i] = one_next[kPhiDot];
        x.p[i] = one_next[kP];
        x.p_dot[i] = one_next[kPDot];
      }
    }
    for (int i = 0; i < lanes; ++i) {
      s_next[kPhi * count + start + i] = x.phi[i];
      s_next[kPhiDot * count + start + i] = x.phi_dot[i];
      s_next[kP * count + start + i] = x.p[i];
      s_next[kPDot * count + start + i] = x.p_dot[i];
    }
  }
}

void CartPole::IsFailureBatch(const double* s, int count, char* failed) const {
  for (int i = 0; i < count; ++i) {
    const bool finite = std::isfinite(s[i]) & std::isfinite(s[count + i]) &
                        std::isfinite(s[2 * count + i]) & std::isfinite(s[3 * count + i]);
    failed[i] = finite ? 0 : 1;
  }
}

void CartPole::SampleInitialState(double* s, Rng& rng) const {
  auto uniform = [&rng](double half_width) { return half_width * (2.0 * Uniform01(rng) - 1.0); };
  s[kPhi] = uniform(parameters_.initial_phi_half_width);
  s[kPhiDot] = uniform(parameters_.initial_phi_dot_half_width);
  s[kP] = uniform(parameters_.initial_p_half_width);
  s[kPDot] = uniform(parameters_.initial_p_dot_half_width);
}

void CartPole::InitialStateFromNormals(const double* z, double* s) const {
  auto uniform = [](double half_width, double normal) {
    return half_width * (2.0 * StandardNormalCdf(normal) - 1.0);
  };
  s[kPhi] = uniform(parameters_.initial_phi_half_width, z[kPhi]);
  s[kPhiDot] = uniform(parameters_.initial_phi_dot_half_width, z[kPhiDot]);
  s[kP] = uniform(parameters_.initial_p_half_width, z[kP]);
  s[kPDot] = uniform(parameters_.initial_p_dot_half_width, z[kPDot]);
}

double CartPole::Energy(const State& s) const {
  const double m = parameters_.pole_mass;
  const double total_mass = parameters_.cart_mass + m;
  const double l = parameters_.pole_length;
  const double kinetic = 0.5 * total_mass * s[kPDot] * s[kPDot] +
                         0.5 * m * l * std::cos(s[kPhi]) * s[kPDot] * s[kPhiDot] +
                         m * l * l * s[kPhiDot] * s[kPhiDot] / 6.0;
  const double potential = m * parameters_.gravity * 0.5 * l * std::cos(s[kPhi]);
  return kinetic + potential;
}

}  // namespace bps
