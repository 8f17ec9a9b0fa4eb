#include "policies/fuzzy_pd_policy.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "math/unit_ratio.h"

namespace bps {
namespace {

// The inference in closed form. With a = x / E and b = y / D clamped to [-1, 1], the memberships
// on the active cell are mu_Z = 1 - |a| and mu_N or mu_P = |a| (likewise for b); the weights
// mu_e mu_e_dot of the four active rules sum to 1 (a uniform triangular partition of unity),
// so the centre of gravity is the weighted sum itself, the bilinear interpolation of table 5.1
// over the cell:
//   same signs (cells Z-P x Z-P, N-Z x N-Z): u = -C (a + b - a |b|)
//     e.g. a, b >= 0: w_ZP b + w_PZ a (1 - b) ... = -C [(1 - a) b + a (1 - b) + a b]
//   opposite signs (Z-P x N-Z, N-Z x Z-P):   u = -C (a + b)
//     e.g. a >= 0 > b: -C [a (1 + b) - (1 - a)(-b)] (the P-N rule is C_0 = 0)
// which is the header's table. `same` uses a >= 0 and b >= 0 (so -0.0 counts as positive): at
// a kink this picks the cell on the side of increasing x (or y), the header's convention.
//
// Exact oddness: (-a, -b) flips `same` only where a = 0 or b = 0, where a |b| is zero anyway;
// a + b and a |b| change sign exactly (IEEE rounding is symmetric), so u(-e, -e_dot) = -u to
// the last bit.
//
// std::min / std::max keep a NaN input NaN (the comparison is false), so a non-finite state
// gives a NaN action, as the plant's failure test expects.
struct Normalised {
  double a = 0.0;     // clamped x / E
  double b = 0.0;     // clamped y / D
  double same = 0.0;  // 1 when a and b are on the same side (a >= 0 counting as positive)
};

Normalised Normalise(double x, double y, double error_universe, double rate_universe) {
  Normalised n;
  n.a = std::min(std::max(x / error_universe, -1.0), 1.0);
  n.b = std::min(std::max(y / rate_universe, -1.0), 1.0);
  n.same = static_cast<double>((n.a >= 0.0) == (n.b >= 0.0));
  return n;
}

double Evaluate(const Normalised& n, double consequent) {
  return -consequent * ((n.a + n.b) - n.same * n.a * std::abs(n.b));
}

// 1 when a raw normalised input v is inside the universe by the derivative convention
// (v in [-1, 1): a = 1 is saturated, a = -1 is not); 0 when saturated or NaN.
double Inside(double v) { return static_cast<double>((v >= -1.0) & (v < 1.0)); }

std::string Format(double value) {
  std::ostringstream out;
  out << std::setprecision(10) << value;
  return out.str();
}

[[noreturn]] void Reject(const std::string& problem) {
  throw std::invalid_argument("FuzzyPdParameters: " + problem);
}

void Validate(const FuzzyPdParameters& p) {
  if (p.state_dim < 1) Reject("state_dim must be >= 1, got " + std::to_string(p.state_dim));
  if (p.action_dim != 1) {
    Reject("action_dim must be 1 (one fuzzy output), got " + std::to_string(p.action_dim));
  }
  if (p.error_index < 0 || p.error_index >= p.state_dim) {
    Reject("error_index must be in [0, " + std::to_string(p.state_dim - 1) + "], got " +
           std::to_string(p.error_index));
  }
  if (p.rate_index < 0 || p.rate_index >= p.state_dim) {
    Reject("rate_index must be in [0, " + std::to_string(p.state_dim - 1) + "], got " +
           std::to_string(p.rate_index));
  }
  if (!(std::isfinite(p.sigma) && p.sigma > 0.0)) {
    Reject("sigma must be finite and > 0, got " + Format(p.sigma));
  }
  if (!(std::isfinite(p.error_universe) && p.error_universe > 0.0)) {
    Reject("error_universe must be finite and > 0, got " + Format(p.error_universe));
  }
  if (!(std::isfinite(p.rate_universe) && p.rate_universe > 0.0)) {
    Reject("rate_universe must be finite and > 0, got " + Format(p.rate_universe));
  }
  if (!std::isfinite(p.consequent)) {
    Reject("consequent must be finite, got " + Format(p.consequent));
  }
}

}  // namespace

FuzzyPdPolicy::FuzzyPdPolicy(const FuzzyPdParameters& parameters) : parameters_(parameters) {
  Validate(parameters_);
}

double FuzzyPdPolicy::Output(double k_e, double k_d, double e, double e_dot, double* du_dk_e,
                             double* du_dk_d) const {
  const double E = parameters_.error_universe, D = parameters_.rate_universe;
  const double C = parameters_.consequent;
  const double x = k_e * e, y = k_d * e_dot;
  const Normalised n = Normalise(x, y, E, D);
  // du/da = -C (1 - same |b|), du/db = -C (1 - same |a|) on the active cell; zero when the
  // input is saturated. Chain rule: du/dk_e = du/da (1 / E) e, du/dk_d = du/db (1 / D) e_dot.
  if (du_dk_e != nullptr) {
    *du_dk_e = -C * (1.0 - n.same * std::abs(n.b)) * Inside(x / E) / E * e;
  }
  if (du_dk_d != nullptr) {
    *du_dk_d = -C * (1.0 - n.same * std::abs(n.a)) * Inside(y / D) / D * e_dot;
  }
  return Evaluate(n, C);
}

std::vector<std::string> FuzzyPdPolicy::parameter_units(
    const std::vector<std::string>& state_units, const std::vector<std::string>&) const {
  const auto unit = [&](int index) {
    return index >= 0 && index < static_cast<int>(state_units.size()) ? state_units[index]
                                                                       : std::string();
  };
  return {UnitRatio("rad", unit(parameters_.error_index)),
          UnitRatio("rad/s", unit(parameters_.rate_index))};
}

void FuzzyPdPolicy::Mean(const double* theta, const double* s, double* a_mean) const {
  a_mean[0] = Output(theta[0], theta[1], -s[parameters_.error_index], -s[parameters_.rate_index]);
}

void FuzzyPdPolicy::MeanBatch(const double* theta, const double* s, int count,
                              double* a_mean) const {
  // The particle filter's hot path. The particles' signs are mixed (they scatter around the
  // upright), so a scalar loop mispredicts the clamps and the cell choice; Eigen's packet
  // min / max / select are branch-free (about 5x faster measured on random inputs). The same
  // IEEE operations in the same order as Output, so the results agree with Mean (bit for bit in
  // a build without FMA contraction).
  const double E = parameters_.error_universe, D = parameters_.rate_universe;
  const double C = parameters_.consequent;
  const double k_e = theta[0], k_d = theta[1];
  const Eigen::Map<const Eigen::ArrayXd> error(s + parameters_.error_index * count, count);
  const Eigen::Map<const Eigen::ArrayXd> rate(s + parameters_.rate_index * count, count);
  Eigen::Map<Eigen::ArrayXd> u(a_mean, count);
  constexpr int kChunk = 256;  // fixed-size temporaries on the stack, no allocation
  Eigen::Array<double, kChunk, 1> a_buffer, b_buffer, same_buffer;
  for (int start = 0; start < count; start += kChunk) {
    const int m = std::min(kChunk, count - start);
    auto a = a_buffer.head(m);
    auto b = b_buffer.head(m);
    auto same = same_buffer.head(m);
    // e = -s[error_index]: k_e * e, then / E, as in Output.
    a = ((k_e * -error.segment(start, m)) / E).max(-1.0).min(1.0);
    b = ((k_d * -rate.segment(start, m)) / D).max(-1.0).min(1.0);
    same = ((a >= 0.0) == (b >= 0.0)).cast<double>();
    u.segment(start, m) = -C * ((a + b) - same * a * b.abs());
  }
}

void FuzzyPdPolicy::SampleAction(const double* theta, const double* s, double* a, Rng& rng,
                                 bool noise_free) const {
  const double u =
      Output(theta[0], theta[1], -s[parameters_.error_index], -s[parameters_.rate_index]);
  a[0] = noise_free ? u : u + parameters_.sigma * StandardNormal(rng);
}

void FuzzyPdPolicy::AccumulateGradLogDensity(const double* theta, const double* s,
                                             const double* a, double* grad) const {
  double du_dk_e = 0.0, du_dk_d = 0.0;
  const double u = Output(theta[0], theta[1], -s[parameters_.error_index],
                          -s[parameters_.rate_index], &du_dk_e, &du_dk_d);
  // log h = -(a - u)^2 / (2 sigma^2) + const, so d log h / d theta = (a - u) / sigma^2 du/dtheta.
  const double residual = (a[0] - u) / (parameters_.sigma * parameters_.sigma);
  grad[0] += residual * du_dk_e;
  grad[1] += residual * du_dk_d;
}

}  // namespace bps
