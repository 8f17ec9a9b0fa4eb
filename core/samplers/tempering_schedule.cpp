#include "samplers/tempering_schedule.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "math/log_sum_exp.h"

namespace bps {

namespace {

constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();

// delta * log_j_hat with the convention w = J_hat^0 = 1 at delta = 0 (also for J_hat = 0).
double Scaled(double delta, double log_j_hat) { return delta == 0.0 ? 0.0 : delta * log_j_hat; }

// The W-mass (W normalised) of the particles with a finite log J_hat: CESS / M as delta -> 0+.
double AliveMass(const std::vector<double>& log_weights, const std::vector<double>& log_j_hat) {
  const double log_total = LogSumExp(log_weights);
  if (log_total == kMinusInfinity) return 0.0;
  double alive = 0.0;
  for (std::size_t i = 0; i < log_weights.size(); ++i) {
    if (log_j_hat[i] > kMinusInfinity) alive += std::exp(log_weights[i] - log_total);
  }
  return alive;
}

}  // namespace

double ConditionalEssFraction(const std::vector<double>& log_weights,
                              const std::vector<double>& log_j_hat, double delta) {
  if (log_weights.size() != log_j_hat.size()) {
    throw std::invalid_argument("ConditionalEssFraction: " + std::to_string(log_weights.size()) +
                                " weights but " + std::to_string(log_j_hat.size()) +
                                " estimates");
  }
  const double log_total = LogSumExp(log_weights);
  if (log_total == kMinusInfinity) return 0.0;
  // log(W_i w_i) and log(W_i w_i^2) with W normalised.
  std::vector<double> first(log_weights.size()), second(log_weights.size());
  for (std::size_t i = 0; i < log_weights.size(); ++i) {
    const double log_w = log_weights[i] - log_total;
    first[i] = log_w + Scaled(delta, log_j_hat[i]);
    second[i] = log_w + 2.0 * Scaled(delta, log_j_hat[i]);
  }
  const double log_first = LogSumExp(first);
  if (log_first == kMinusInfinity) return 0.0;
  // (sum W w)^2 / sum W w^2 <= 1 by Cauchy-Schwarz; the min only removes rounding above 1.
  return std::min(1.0, std::exp(2.0 * log_first - LogSumExp(second)));
}

NextTemperature FindNextTemperature(const std::vector<double>& log_weights,
                                    const std::vector<double>& log_j_hat, double beta,
                                    double final_beta, double target_fraction,
                                    double tolerance) {
  const double alive = AliveMass(log_weights, log_j_hat);
  if (!(alive > 0.0)) {
    std::ostringstream message;
    message << "tempered SMC: every particle has zero weight after beta = " << beta
            << " (all log J_hat are -inf)";
    throw std::runtime_error(message.str());
  }
  NextTemperature next;
  // f(0+) = alive >= aimed > f(hi) below keeps a sign change in [lo, hi] for the bisection,
  // which then finds a root of the continuous f whether or not f is monotone.
  next.aimed_fraction = alive >= target_fraction ? target_fraction : target_fraction * alive;
  const double span = final_beta - beta;
  const double at_final = ConditionalEssFraction(log_weights, log_j_hat, span);
  if (at_final >= next.aimed_fraction) {
    next.beta = final_beta;
    next.ess_fraction = at_final;
    next.capped = true;
    return next;
  }
  double lo = 0.0, hi = span;
  double mid = 0.5 * span, fraction = at_final;
  // 200 halvings reach the resolution of a double from any span; the loop ends earlier, at the
  // tolerance, or when lo and hi are adjacent doubles.
  for (int i = 0; i < 200; ++i) {
    mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    fraction = ConditionalEssFraction(log_weights, log_j_hat, mid);
    if (std::abs(fraction - next.aimed_fraction) <= tolerance) break;
    if (fraction > next.aimed_fraction) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  next.beta = std::min(final_beta, beta + mid);
  next.ess_fraction = fraction;
  next.capped = next.beta == final_beta;
  return next;
}

}  // namespace bps
