#include "plants/ballbot/ballbot.h"

#include <algorithm>
#include <cmath>

#include "math/vector_sincos.h"

namespace bps {

namespace {

using std::pow;
using std::sqrt;

// The generated functions take every angle and rate, whether or not an expression uses it.
// They, the solve and the derivative are inlined into the lane loop (a call there stops GCC
// vectorising it, and would leave the AVX2 clone of Rk4Lanes calling baseline code).
#define BPS_BALLBOT_INLINE inline __attribute__((always_inline))
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-parameter"
#include "plants/ballbot/ballbot_equations.inc"
#pragma GCC diagnostic pop

constexpr int kDof = 5;  // q = (phi_x, phi_y, phi_z, theta_x, theta_y)
// Where q_k and q_dot_k sit in the state.
constexpr int kAngleIndex[kDof] = {Ballbot::kPhiX, Ballbot::kPhiY, Ballbot::kPhiZ,
                                   Ballbot::kThetaX, Ballbot::kThetaY};
constexpr int kRateIndex[kDof] = {Ballbot::kPhiXDot, Ballbot::kPhiYDot, Ballbot::kPhiZDot,
                                  Ballbot::kThetaXDot, Ballbot::kThetaYDot};

// Solves M x = b for the symmetric positive definite 5 x 5 M given by its upper triangle row by
// row (the generated order), by Cholesky M = L L^T. M is a kinetic-energy Hessian, positive
// definite at every configuration, so no pivoting is needed. The loops are unrolled completely
// (a loop left inside the lane loop of DerivativeLanes stops it vectorising).
BPS_BALLBOT_INLINE void SolveMass(const double* upper, const double* b, double* x) {
  double a[kDof][kDof];
  int index = 0;
  #pragma GCC unroll 8
  for (int i = 0; i < kDof; ++i) {
    #pragma GCC unroll 8
    for (int j = i; j < kDof; ++j) a[j][i] = upper[index++];  // lower triangle of M
  }
  double l[kDof][kDof] = {};
  double inverse_diagonal[kDof];
  #pragma GCC unroll 8
  for (int j = 0; j < kDof; ++j) {
    double diagonal = a[j][j];
    #pragma GCC unroll 8
    for (int k = 0; k < j; ++k) diagonal -= l[j][k] * l[j][k];
    const double root = std::sqrt(diagonal);
    l[j][j] = root;
    inverse_diagonal[j] = 1.0 / root;
    #pragma GCC unroll 8
    for (int i = j + 1; i < kDof; ++i) {
      double value = a[i][j];
      #pragma GCC unroll 8
      for (int k = 0; k < j; ++k) value -= l[i][k] * l[j][k];
      l[i][j] = value * inverse_diagonal[j];
    }
  }
  double y[kDof];
  #pragma GCC unroll 8
  for (int i = 0; i < kDof; ++i) {
    double value = b[i];
    #pragma GCC unroll 8
    for (int k = 0; k < i; ++k) value -= l[i][k] * y[k];
    y[i] = value * inverse_diagonal[i];
  }
  #pragma GCC unroll 8
  for (int i = kDof - 1; i >= 0; --i) {
    double value = y[i];
    #pragma GCC unroll 8
    for (int k = i + 1; k < kDof; ++k) value -= l[k][i] * x[k];
    x[i] = value * inverse_diagonal[i];
  }
}

// q_dd at (sin, cos of the body angles, q_dot, tau).
BPS_BALLBOT_INLINE void Accelerations(const double* k, double sx, double cx, double sy, double cy, double sz,
                          double cz, const double* qd, const double* tau, double* qdd) {
  double m[15], rhs[kDof];
  BallbotMassMatrix(k, sx, cx, sy, cy, sz, cz, m);
  BallbotRightHandSide(k, sx, cx, sy, cy, sz, cz, qd[0], qd[1], qd[2], qd[3], qd[4], tau[0],
                       tau[1], tau[2], rhs);
  SolveMass(m, rhs, qdd);
}

// ds/dt of one state with the library's sin and cos.
inline void ScalarDerivative(const double* k, const double* s, const double* tau, double* ds) {
  double qd[kDof], qdd[kDof];
  for (int i = 0; i < kDof; ++i) qd[i] = s[kRateIndex[i]];
  Accelerations(k, std::sin(s[Ballbot::kPhiX]), std::cos(s[Ballbot::kPhiX]),
                std::sin(s[Ballbot::kPhiY]), std::cos(s[Ballbot::kPhiY]),
                std::sin(s[Ballbot::kPhiZ]), std::cos(s[Ballbot::kPhiZ]), qd, tau, qdd);
  for (int i = 0; i < kDof; ++i) {
    ds[kAngleIndex[i]] = qd[i];
    ds[kRateIndex[i]] = qdd[i];
  }
}

BallbotConstants ConstantsOf(const BallbotParameters& p) {
  return {p.ball_radius,     p.ball_mass,       p.ball_inertia,   p.wheel_radius,
          p.wheel_inertia,   p.body_mass,       p.body_com_height, p.body_inertia_x,
          p.body_inertia_y,  p.body_inertia_z,  p.gravity,        std::sin(p.wheel_zenith),
          std::cos(p.wheel_zenith)};
}

bool TiltsWithin(const double* s, double limit) {
  return std::abs(s[Ballbot::kPhiX]) <= limit && std::abs(s[Ballbot::kPhiY]) <= limit;
}

// Particles advanced together by StepBatch, structure-of-arrays: lane i of component c at
// [c][i] (8 lanes = two AVX2 registers of doubles).
constexpr int kLanes = 8;
using Lanes = double[Ballbot::kStateDim][kLanes];

// ds/dt of every lane, with VectorSinCos so that the loop over lanes may vectorise.
BPS_BALLBOT_INLINE void DerivativeLanes(const double* k, const double (&tau)[Ballbot::kActionDim][kLanes],
                            const Lanes& y, Lanes& dy) {
  for (int lane = 0; lane < kLanes; ++lane) {
    double sx, cx, sy, cy, sz, cz;
    VectorSinCos(y[Ballbot::kPhiX][lane], sx, cx);
    VectorSinCos(y[Ballbot::kPhiY][lane], sy, cy);
    VectorSinCos(y[Ballbot::kPhiZ][lane], sz, cz);
    double qd[kDof], qdd[kDof];
#pragma GCC unroll 8
    for (int i = 0; i < kDof; ++i) qd[i] = y[kRateIndex[i]][lane];
    const double torque[Ballbot::kActionDim] = {tau[0][lane], tau[1][lane], tau[2][lane]};
    Accelerations(k, sx, cx, sy, cy, sz, cz, qd, torque, qdd);
#pragma GCC unroll 8
    for (int i = 0; i < kDof; ++i) {
      dy[kAngleIndex[i]][lane] = qd[i];
      dy[kRateIndex[i]][lane] = qdd[i];
    }
  }
}

// One RK4 step of every lane, in place; compiled for AVX2 and the baseline, chosen at load time
// (as the cart-pole's).
__attribute__((target_clones("avx2", "default")))
void Rk4Lanes(const double* k, double h, const double (&tau)[Ballbot::kActionDim][kLanes],
              Lanes& x) {
  Lanes k1, k2, k3, k4, y;
  auto add_scaled = [&x, &y](double scale, const Lanes& slope) {
    for (int c = 0; c < Ballbot::kStateDim; ++c) {
      for (int lane = 0; lane < kLanes; ++lane) y[c][lane] = x[c][lane] + scale * slope[c][lane];
    }
  };
  DerivativeLanes(k, tau, x, k1);
  add_scaled(0.5 * h, k1);
  DerivativeLanes(k, tau, y, k2);
  add_scaled(0.5 * h, k2);
  DerivativeLanes(k, tau, y, k3);
  add_scaled(h, k3);
  DerivativeLanes(k, tau, y, k4);
  const double sixth = h / 6.0;
  for (int c = 0; c < Ballbot::kStateDim; ++c) {
    for (int lane = 0; lane < kLanes; ++lane) {
      x[c][lane] += sixth * (k1[c][lane] + 2.0 * (k2[c][lane] + k3[c][lane]) + k4[c][lane]);
    }
  }
}

}  // namespace

Ballbot::Ballbot(const BallbotParameters& parameters)
    : parameters_(parameters), coefficients_(kBallbotCoefficientCount) {
  BallbotCoefficients(ConstantsOf(parameters_), coefficients_.data());
}

std::vector<std::string> Ballbot::state_names() const {
  return {"phi_x",   "phi_x_dot",   "phi_y",   "phi_y_dot",   "phi_z",
          "phi_z_dot", "theta_x", "theta_x_dot", "theta_y", "theta_y_dot"};
}

std::vector<std::string> Ballbot::state_units() const {
  return {"rad", "rad/s", "rad", "rad/s", "rad", "rad/s", "rad", "rad/s", "rad", "rad/s"};
}

PlantTask Ballbot::task() const {
  PlantTask task;
  task.reported_signals = {"phi_x", "phi_y", "tau_1", "tau_2", "tau_3"};
  // The tilts a balancing run is judged by, and the three wheel torques that hold them.
  task.time_response_signals = task.reported_signals;
  task.success_bounds = {{kPhiX, parameters_.max_tilt}, {kPhiY, parameters_.max_tilt}};
  task.region_bounds = task.success_bounds;
  task.region_text = "|phi_x| <= 20 deg and |phi_y| <= 20 deg";
  return task;
}

void Ballbot::TestRunInitialState(double* s) const {
  std::fill(s, s + kStateDim, 0.0);
  constexpr double kTilt = 5.0 * 3.14159265358979323846 / 180.0;
  s[kPhiX] = kTilt / std::sqrt(2.0);
  s[kPhiY] = kTilt / std::sqrt(2.0);
}

std::vector<SignalInfo> Ballbot::OutputSignals() const {
  return {{"x_ball", "m"}, {"y_ball", "m"}, {"tilt", "rad"}};
}

void Ballbot::Outputs(const double* s, const double*, double* out) const {
  out[0] = parameters_.ball_radius * s[kThetaY];
  out[1] = -parameters_.ball_radius * s[kThetaX];
  out[2] = std::acos(std::clamp(std::cos(s[kPhiX]) * std::cos(s[kPhiY]), -1.0, 1.0));
}

Ballbot::State Ballbot::Derivative(const State& s, const Torques& tau) const {
  State ds;
  ScalarDerivative(coefficients_.data(), s.data(), tau.data(), ds.data());
  return ds;
}

bool Ballbot::Step(const double* s, const double* a, double* s_next, Rng&) const {
  const double* k = coefficients_.data();
  const double h = parameters_.dt;
  double k1[kStateDim], k2[kStateDim], k3[kStateDim], k4[kStateDim], y[kStateDim];
  ScalarDerivative(k, s, a, k1);
  for (int c = 0; c < kStateDim; ++c) y[c] = s[c] + 0.5 * h * k1[c];
  ScalarDerivative(k, y, a, k2);
  for (int c = 0; c < kStateDim; ++c) y[c] = s[c] + 0.5 * h * k2[c];
  ScalarDerivative(k, y, a, k3);
  for (int c = 0; c < kStateDim; ++c) y[c] = s[c] + h * k3[c];
  ScalarDerivative(k, y, a, k4);
  const double sixth = h / 6.0;
  for (int c = 0; c < kStateDim; ++c) {
    s_next[c] = s[c] + sixth * (k1[c] + 2.0 * (k2[c] + k3[c]) + k4[c]);
  }
  return !IsFailure(s_next);
}

void Ballbot::StepBatch(const double* s, const double* a, int count, double* s_next,
                        Rng& rng) const {
  for (int start = 0; start < count; start += kLanes) {
    const int lanes = std::min(kLanes, count - start);
    Lanes x;
    double tau[kActionDim][kLanes];
    double largest_angle = 0.0;
    // Short chunks are padded with copies of their last particle; the padding is not written.
    for (int lane = 0; lane < kLanes; ++lane) {
      const int particle = start + std::min(lane, lanes - 1);
      for (int c = 0; c < kStateDim; ++c) x[c][lane] = s[c * count + particle];
      for (int j = 0; j < kActionDim; ++j) tau[j][lane] = a[j * count + particle];
      for (int c : {kPhiX, kPhiY, kPhiZ}) {
        largest_angle = std::max(largest_angle, std::abs(x[c][lane]));
      }
    }
    // A NaN angle compares false here and takes the vector path, which returns NaN for it.
    if (largest_angle <= kVectorSinCosMaxArgument) {
      Rk4Lanes(coefficients_.data(), parameters_.dt, tau, x);
    } else {
      // A yaw spun round thousands of times: the vector sine would lose accuracy.
      for (int lane = 0; lane < lanes; ++lane) {
        double one[kStateDim], one_next[kStateDim];
        const double torque[kActionDim] = {tau[0][lane], tau[1][lane], tau[2][lane]};
        for (int c = 0; c < kStateDim; ++c) one[c] = x[c][lane];
        Step(one, torque, one_next, rng);
        for (int c = 0; c < kStateDim; ++c) x[c][lane] = one_next[c];
      }
    }
    for (int lane = 0; lane < lanes; ++lane) {
      for (int c = 0; c < kStateDim; ++c) s_next[c * count + start + lane] = x[c][lane];
    }
  }
}

void Ballbot::SampleInitialState(double* s, Rng& rng) const {
  auto uniform = [&rng](double half_width) { return half_width * (2.0 * Uniform01(rng) - 1.0); };
  std::fill(s, s + kStateDim, 0.0);
  s[kPhiX] = parameters_.initial_phi_x + uniform(parameters_.initial_tilt_half_width);
  s[kPhiY] = parameters_.initial_phi_y + uniform(parameters_.initial_tilt_half_width);
  s[kPhiZ] = uniform(parameters_.initial_yaw_half_width);
}

void Ballbot::InitialStateFromNormals(const double* z, double* s) const {
  auto uniform = [](double half_width, double normal) {
    return half_width * (2.0 * StandardNormalCdf(normal) - 1.0);
  };
  std::fill(s, s + kStateDim, 0.0);
  s[kPhiX] = parameters_.initial_phi_x + uniform(parameters_.initial_tilt_half_width, z[0]);
  s[kPhiY] = parameters_.initial_phi_y + uniform(parameters_.initial_tilt_half_width, z[1]);
  s[kPhiZ] = uniform(parameters_.initial_yaw_half_width, z[2]);
}

bool Ballbot::IsFailure(const double* s) const {
  bool finite = true;
  for (int c = 0; c < kStateDim; ++c) finite &= std::isfinite(s[c]);
  return !(finite && TiltsWithin(s, parameters_.max_tilt));
}

void Ballbot::IsFailureBatch(const double* s, int count, char* failed) const {
  for (int i = 0; i < count; ++i) {
    bool finite = true;
    for (int c = 0; c < kStateDim; ++c) finite &= std::isfinite(s[c * count + i]);
    const bool upright = std::abs(s[kPhiX * count + i]) <= parameters_.max_tilt &&
                         std::abs(s[kPhiY * count + i]) <= parameters_.max_tilt;
    failed[i] = (finite && upright) ? 0 : 1;
  }
}

double Ballbot::Energy(const State& s) const {
  double energy = 0.0;
  BallbotEnergy(coefficients_.data(), std::sin(s[kPhiX]), std::cos(s[kPhiX]), std::sin(s[kPhiY]),
                std::cos(s[kPhiY]), std::sin(s[kPhiZ]), std::cos(s[kPhiZ]), s[kPhiXDot],
                s[kPhiYDot], s[kPhiZDot], s[kThetaXDot], s[kThetaYDot], &energy);
  return energy;
}

Ballbot::Torques Ballbot::WheelRates(const State& s) const {
  Torques psi_dot;
  BallbotWheelRates(coefficients_.data(), std::sin(s[kPhiX]), std::cos(s[kPhiX]),
                    std::sin(s[kPhiY]), std::cos(s[kPhiY]), std::sin(s[kPhiZ]),
                    std::cos(s[kPhiZ]), s[kPhiXDot], s[kPhiYDot], s[kPhiZDot], s[kThetaXDot],
                    s[kThetaYDot], psi_dot.data());
  return psi_dot;
}

}  // namespace bps
