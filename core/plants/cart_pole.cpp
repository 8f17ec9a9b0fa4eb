#include "plants/cart_pole.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "math/lane_sincos.h"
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

// The lanes' state, component by component: [kPhi][lane] and so on.
using Lanes = double[CartPole::kStateDim][kLanes];

// The derivative of every lane: the equations of CartPoleDerivative, with VectorSinCos, in the
// same operation order (StepBatch must stay bitwise what it was: the pinned outputs of the
// N > 1 presets depend on its last bits). dy[kPhi] = y[kPhiDot] and dy[kP] = y[kPDot] are not
// stored: the caller reads the rates directly.
inline __attribute__((always_inline)) void AccelerationLanes(const CartPoleCoefficients& c,
                                                             const double* force,
                                                             const double* phi,
                                                             const double* phi_dot,
                                                             const double* p_dot,
                                                             double* phi_dd, double* p_dd) {
  for (int i = 0; i < kLanes; ++i) {
    double sin_phi, cos_phi;
    LaneSinCos(phi[i], sin_phi, cos_phi);
    const double phi_dot_sq = phi_dot[i] * phi_dot[i];
    const double f = force[i] - c.b * p_dot[i];
    const double inverse_d = 1.0 / (c.four_total_mass - c.three_m * cos_phi * cos_phi);
    phi_dd[i] = (-c.three_m_l * phi_dot_sq * sin_phi * cos_phi + c.six_total_mass_g * sin_phi -
                 6.0 * f * cos_phi) *
                inverse_d * c.inverse_l;
    p_dd[i] = (c.two_m_l * phi_dot_sq * sin_phi - c.three_m_g * sin_phi * cos_phi + 4.0 * f) *
              inverse_d;
  }
}

// One RK4 step of 8 lanes from in[k * in_stride + lane] into out[k * out_stride + lane] (rows
// of the particles' arrays, or of a padded copy), as CartPole::Step computes it (the stage rates
// phi_dot_k, p_dot_k and accelerations; the cart position never enters a derivative). Compiled
// twice, for AVX2 and for the baseline, and chosen at load time by the CPU (GCC's
// target_clones), so the binary runs everywhere; not "arch=x86-64-v3", whose FMA contraction
// would change the last bits.
__attribute__((target_clones("avx2", "default")))
void Rk4Lanes(const CartPoleCoefficients& c, double h, const double* force, const double* in,
              int in_stride, double* out, int out_stride) {
  double phi[kLanes], phi_dot[kLanes], p[kLanes], p_dot[kLanes];
  for (int i = 0; i < kLanes; ++i) {
    phi[i] = in[CartPole::kPhi * in_stride + i];
    phi_dot[i] = in[CartPole::kPhiDot * in_stride + i];
    p[i] = in[CartPole::kP * in_stride + i];
    p_dot[i] = in[CartPole::kPDot * in_stride + i];
  }
  double phi_dd1[kLanes], p_dd1[kLanes], phi_dd2[kLanes], p_dd2[kLanes];
  double phi_dd3[kLanes], p_dd3[kLanes], phi_dd4[kLanes], p_dd4[kLanes];
  double angle[kLanes], rate2[kLanes], velocity2[kLanes], rate3[kLanes], velocity3[kLanes];
  double rate4[kLanes], velocity4[kLanes];
  const double half_h = 0.5 * h;
  AccelerationLanes(c, force, phi, phi_dot, p_dot, phi_dd1, p_dd1);
  for (int i = 0; i < kLanes; ++i) {
    rate2[i] = phi_dot[i] + half_h * phi_dd1[i];
    velocity2[i] = p_dot[i] + half_h * p_dd1[i];
    angle[i] = phi[i] + half_h * phi_dot[i];
  }
  AccelerationLanes(c, force, angle, rate2, velocity2, phi_dd2, p_dd2);
  for (int i = 0; i < kLanes; ++i) {
    rate3[i] = phi_dot[i] + half_h * phi_dd2[i];
    velocity3[i] = p_dot[i] + half_h * p_dd2[i];
    angle[i] = phi[i] + half_h * rate2[i];
  }
  AccelerationLanes(c, force, angle, rate3, velocity3, phi_dd3, p_dd3);
  for (int i = 0; i < kLanes; ++i) {
    rate4[i] = phi_dot[i] + h * phi_dd3[i];
    velocity4[i] = p_dot[i] + h * p_dd3[i];
    angle[i] = phi[i] + h * rate3[i];
  }
  AccelerationLanes(c, force, angle, rate4, velocity4, phi_dd4, p_dd4);
  const double sixth = h / 6.0;
  for (int i = 0; i < kLanes; ++i) {
    out[CartPole::kPhi * out_stride + i] =
        phi[i] + sixth * (phi_dot[i] + 2.0 * (rate2[i] + rate3[i]) + rate4[i]);
    out[CartPole::kPhiDot * out_stride + i] =
        phi_dot[i] + sixth * (phi_dd1[i] + 2.0 * (phi_dd2[i] + phi_dd3[i]) + phi_dd4[i]);
    out[CartPole::kP * out_stride + i] =
        p[i] + sixth * (p_dot[i] + 2.0 * (velocity2[i] + velocity3[i]) + velocity4[i]);
    out[CartPole::kPDot * out_stride + i] =
        p_dot[i] + sixth * (p_dd1[i] + 2.0 * (p_dd2[i] + p_dd3[i]) + p_dd4[i]);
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
  task.time_response_signals = task.reported_signals;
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
    double largest_angle = 0.0;
    if (lanes == kLanes) {
      // A whole chunk: straight from the particles' rows into theirs.
      for (int i = 0; i < kLanes; ++i) {
        largest_angle = std::max(largest_angle, std::abs(s[kPhi * count + start + i]));
      }
      if (largest_angle <= kVectorSinCosMaxArgument) {
        Rk4Lanes(coefficients_, parameters_.dt, a + start, s + start, count, s_next + start,
                 count);
        continue;
      }
    }
    // A short chunk, padded with copies of its last particle (the padding is not written), or
    // one with a pole spun round too far for the vector sine.
    Lanes x, next;
    double force[kLanes];
    for (int i = 0; i < kLanes; ++i) {
      const int particle = start + std::min(i, lanes - 1);
      for (int k = 0; k < kStateDim; ++k) x[k][i] = s[k * count + particle];
      force[i] = a[particle];
      largest_angle = std::max(largest_angle, std::abs(x[kPhi][i]));
    }
    if (largest_angle <= kVectorSinCosMaxArgument) {
      Rk4Lanes(coefficients_, parameters_.dt, force, x[0], kLanes, next[0], kLanes);
    } else {
      // A pole spun round more than ~16,000 times: the vector sine would lose accuracy, so
      // take the library's for the whole chunk (this only happens on the way to a divergence).
      for (int i = 0; i < lanes; ++i) {
        const double one_s[kStateDim] = {x[kPhi][i], x[kPhiDot][i], x[kP][i], x[kPDot][i]};
        double one_next[kStateDim];
        Step(one_s, force + i, one_next, rng);
        for (int k = 0; k < kStateDim; ++k) next[k][i] = one_next[k];
      }
    }
    for (int k = 0; k < kStateDim; ++k) {
      for (int i = 0; i < lanes; ++i) s_next[k * count + start + i] = next[k][i];
    }
  }
}

void CartPole::IsFailureBatch(const double* s, int count, char* failed) const {
  // x - x is exactly 0 for a finite x and NaN otherwise, so the sum is 0 only when all four
  // components are finite: the same test as IsFailure, without branches, so the loop vectorises.
  for (int i = 0; i < count; ++i) {
    const double zero_if_finite = (s[i] - s[i]) + (s[count + i] - s[count + i]) +
                                  (s[2 * count + i] - s[2 * count + i]) +
                                  (s[3 * count + i] - s[3 * count + i]);
    failed[i] = zero_if_finite == 0.0 ? 0 : 1;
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
