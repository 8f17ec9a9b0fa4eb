// The scalar reference loop of `bps bench`.
//
// This file duplicates the cart-pole's equations (core/plants/cart_pole.cpp, SPEC.md 3.1), the
// RK4 step, the linear policy and the quadratic reward ON PURPOSE: it is the hand-written
// baseline that measures what the project's abstractions cost, so it must not call them. Keep
// it in step with the plant by hand (the bench prints how far the two returns differ).

#include "bench_scalar_cart_pole.h"

#include <cmath>

namespace bps::cli {

namespace {

// Thesis table 5.2.
constexpr double kPoleMass = 0.5;      // m, kg
constexpr double kCartMass = 0.5;      // M, kg
constexpr double kPoleLength = 0.6;    // l, m
constexpr double kFriction = 0.1;      // b, N s/m
constexpr double kGravity = 9.81;      // m/s^2
constexpr double kPhiHalfWidth = 0.17453292519943295;  // rad, initial phi ~ U(-10 deg, 10 deg)
constexpr double kPHalfWidth = 0.5;                    // m
// Quadratic reward (thesis eq. 5.13).
constexpr double kQ[4] = {12.0, 1.25, 2.0, 0.25};
constexpr double kC = 0.01;

struct Derivative {
  double phi_dot, phi_dd, p_dot, p_dd;
};

// SPEC.md 3.1 with F = a - b p_dot, D = 4 (M + m) - 3 m cos^2(phi); the same operation order
// as CartPole::Derivative so that the two agree to the last bit where the compiler allows.
inline Derivative Evaluate(double phi, double phi_dot, double p_dot, double a) {
  constexpr double m = kPoleMass;
  constexpr double total_mass = kCartMass + kPoleMass;
  constexpr double l = kPoleLength;
  constexpr double g = kGravity;
  const double sin_phi = std::sin(phi);
  const double cos_phi = std::cos(phi);
  const double phi_dot_sq = phi_dot * phi_dot;
  const double force = a - kFriction * p_dot;
  const double denominator = 4.0 * total_mass - 3.0 * m * cos_phi * cos_phi;
  const double phi_dd = (-3.0 * m * l * phi_dot_sq * sin_phi * cos_phi +
                         6.0 * total_mass * g * sin_phi - 6.0 * force * cos_phi) /
                        (l * denominator);
  const double p_dd =
      (2.0 * m * l * phi_dot_sq * sin_phi - 3.0 * m * g * sin_phi * cos_phi + 4.0 * force) /
      denominator;
  return {phi_dot, phi_dd, p_dot, p_dd};
}

}  // namespace

ScalarEpisodeResult ScalarCartPoleEpisode(const double* theta, Rng& rng) {
  // s_1 ~ eta: phi, phi_dot, p, p_dot in this order, velocities with zero half-width.
  double phi = kPhiHalfWidth * (2.0 * Uniform01(rng) - 1.0);
  double phi_dot = 0.0 * (2.0 * Uniform01(rng) - 1.0);
  double p = kPHalfWidth * (2.0 * Uniform01(rng) - 1.0);
  double p_dot = 0.0 * (2.0 * Uniform01(rng) - 1.0);
  constexpr double h = kScalarDt;
  // RK4 weights as odeint computes them: x + (h/6) k1 + (h/3) k2 + (h/3) k3 + (h/6) k4.
  constexpr double h2 = h * 0.5;
  constexpr double h6 = h * (1.0 / 6.0);
  constexpr double h3 = h * (1.0 / 3.0);
  ScalarEpisodeResult result;
  double discount = 1.0;
  for (int t = 1; t <= kScalarHorizon; ++t) {
    if (!std::isfinite(phi) || !std::isfinite(phi_dot) || !std::isfinite(p) ||
        !std::isfinite(p_dot)) {
      result.discounted_return += discount * kScalarFailure;
      result.steps = t;
      return result;
    }
    double a = 0.0;
    a += theta[0] * phi;
    a += theta[1] * phi_dot;
    a += theta[2] * p;
    a += theta[3] * p_dot;
    a += kScalarSigma * StandardNormal(rng);
    double cost = 0.0;
    cost += kQ[0] * phi * phi;
    cost += kQ[1] * phi_dot * phi_dot;
    cost += kQ[2] * p * p;
    cost += kQ[3] * p_dot * p_dot;
    cost += kC * a * a;
    result.discounted_return += discount * -cost;
    discount *= kScalarGamma;
    if (t < kScalarHorizon) {
      const Derivative k1 = Evaluate(phi, phi_dot, p_dot, a);
      const Derivative k2 = Evaluate(phi + h2 * k1.phi_dot, phi_dot + h2 * k1.phi_dd,
                                     p_dot + h2 * k1.p_dd, a);
      const Derivative k3 = Evaluate(phi + h2 * k2.phi_dot, phi_dot + h2 * k2.phi_dd,
                                     p_dot + h2 * k2.p_dd, a);
      const Derivative k4 = Evaluate(phi + h * k3.phi_dot, phi_dot + h * k3.phi_dd,
                                     p_dot + h * k3.p_dd, a);
      phi = phi + h6 * k1.phi_dot + h3 * k2.phi_dot + h3 * k3.phi_dot + h6 * k4.phi_dot;
      phi_dot = phi_dot + h6 * k1.phi_dd + h3 * k2.phi_dd + h3 * k3.phi_dd + h6 * k4.phi_dd;
      p = p + h6 * k1.p_dot + h3 * k2.p_dot + h3 * k3.p_dot + h6 * k4.p_dot;
      p_dot = p_dot + h6 * k1.p_dd + h3 * k2.p_dd + h3 * k3.p_dd + h6 * k4.p_dd;
    }
  }
  result.steps = kScalarHorizon;
  return result;
}

}  // namespace bps::cli
