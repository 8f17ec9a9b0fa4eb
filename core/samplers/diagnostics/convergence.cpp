#include "samplers/diagnostics/convergence.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <memory>
#include <numeric>
#include <utility>

#include <boost/math/distributions/normal.hpp>
#include <unsupported/Eigen/FFT>

namespace bps {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Phi^-1 in double precision: Boost's default promotes to long double (2-3x slower for an
// accuracy a rank's normal score has no use for).
using DoublePolicy = boost::math::policies::policy<boost::math::policies::promote_double<false>>;
using Normal = boost::math::normal_distribution<double, DoublePolicy>;

// One FFT engine per thread, rebuilt when the length changes: kissfft's plans (twiddle tables)
// cost several transforms to build, and the summary transforms chains of one length; holding
// only the last length bounds the memory (a live summary sees ever-growing lengths).
Eigen::FFT<double>& ThreadFft(int size) {
  thread_local int cached_size = -1;
  thread_local std::unique_ptr<Eigen::FFT<double>> fft;
  if (size != cached_size || !fft) {
    fft = std::make_unique<Eigen::FFT<double>>();
    fft->SetFlag(Eigen::FFT<double>::HalfSpectrum);
    cached_size = size;
  }
  return *fft;
}

bool IsSmooth235(int k) {
  for (int p : {2, 3, 5})
    while (k % p == 0) k /= p;
  return k == 1;
}

// The FFT length for a chain of n draws: at least 2 n (zero padding makes the circular
// correlation the linear one), a multiple of 4 (kissfft's fast real transform) times a 2-3-5
// smooth number (kissfft's fast radices), as Stan's fft_next_good_size does.
int FftSize(int n) {
  int k = std::max(1, (2 * n + 3) / 4);
  while (!IsSmooth235(k)) ++k;
  return 4 * k;
}

bool AllFinite(const ChainDraws& draws) {
  for (const std::vector<double>& chain : draws)
    for (double x : chain)
      if (!std::isfinite(x)) return false;
  return true;
}

// At least one chain, all of the same length.
bool Rectangular(const ChainDraws& draws) {
  if (draws.empty()) return false;
  for (const std::vector<double>& chain : draws)
    if (chain.size() != draws[0].size()) return false;
  return true;
}

std::vector<double> Pooled(const ChainDraws& draws) {
  std::vector<double> pooled;
  for (const std::vector<double>& chain : draws) pooled.insert(pooled.end(), chain.begin(), chain.end());
  return pooled;
}

double Mean(const std::vector<double>& x) {
  return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

// Unbiased variance (denominator n - 1), as R's var().
double Variance(const std::vector<double>& x) {
  const double mean = Mean(x);
  double sum = 0.0;
  for (double v : x) sum += (v - mean) * (v - mean);
  return sum / static_cast<double>(x.size() - 1);
}

// The type-7 sample quantile (R's and numpy's default; Stan's math::quantile) of sorted draws.
double SortedQuantile(const std::vector<double>& x, double p) {
  const double h = (static_cast<double>(x.size()) - 1.0) * p;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, x.size() - 1);
  return x[lo] + (h - static_cast<double>(lo)) * (x[hi] - x[lo]);
}

// Halves of every chain (Stan's split_chains, posterior's .split_chains): the first floor(n/2)
// draws and the last floor(n/2); an odd n drops the middle draw.
ChainDraws Split(const ChainDraws& draws) {
  ChainDraws halves;
  for (const std::vector<double>& chain : draws) {
    const std::size_t half = chain.size() / 2;
    const std::size_t tail_start = (chain.size() + 1) / 2;
    halves.emplace_back(chain.begin(), chain.begin() + static_cast<std::ptrdiff_t>(half));
    halves.emplace_back(chain.begin() + static_cast<std::ptrdiff_t>(tail_start), chain.end());
  }
  return halves;
}

// Blom's normal scores of the pooled average ranks, z = Phi^-1((r - 3/8) / (S + 1/4)), in the
// draws' layout (posterior's z_scale, Stan's rank_transform).
ChainDraws NormalScores(const ChainDraws& draws) {
  std::vector<std::pair<double, std::size_t>> sorted;
  for (std::size_t c = 0; c < draws.size(); ++c)
    for (std::size_t i = 0; i < draws[c].size(); ++i)
      sorted.emplace_back(draws[c][i], c * draws[0].size() + i);
  std::sort(sorted.begin(), sorted.end());
  const double total = static_cast<double>(sorted.size());
  const Normal normal;
  ChainDraws scores = draws;
  for (std::size_t i = 0; i < sorted.size();) {
    std::size_t j = i + 1;
    while (j < sorted.size() && sorted[j].first == sorted[i].first) ++j;
    // Ranks i + 1 .. j share their average.
    const double rank = 0.5 * (static_cast<double>(i + 1) + static_cast<double>(j));
    const double z = boost::math::quantile(normal, (rank - 0.375) / (total + 0.25));
    for (std::size_t k = i; k < j; ++k) {
      const std::size_t index = sorted[k].second;
      scores[index / draws[0].size()][index % draws[0].size()] = z;
    }
    i = j;
  }
  return scores;
}

// The biased autocovariances gamma_k = sum_i c_i c_{i+k} / n (c the centred draws) for
// k = 0..n-1, by the Wiener-Khinchin theorem on the zero-padded FFT. The power spectrum is
// real and even, so its inverse transform is its forward transform / size: one plan serves.
std::vector<double> Autocovariances(const std::vector<double>& x) {
  const int n = static_cast<int>(x.size());
  const int size = FftSize(n);
  Eigen::FFT<double>& fft = ThreadFft(size);
  const double mean = Mean(x);
  std::vector<double> signal(static_cast<std::size_t>(size), 0.0);
  for (int i = 0; i < n; ++i) signal[static_cast<std::size_t>(i)] = x[static_cast<std::size_t>(i)] - mean;
  std::vector<std::complex<double>> spectrum(static_cast<std::size_t>(size / 2 + 1));
  fft.fwd(spectrum.data(), signal.data(), size);
  // The full even power spectrum |X_k|^2, k = 0..size-1, as a real signal.
  for (int k = 0; k <= size / 2; ++k) {
    const double power = std::norm(spectrum[static_cast<std::size_t>(k)]);
    signal[static_cast<std::size_t>(k)] = power;
    if (k > 0) signal[static_cast<std::size_t>(size - k)] = power;
  }
  fft.fwd(spectrum.data(), signal.data(), size);
  // Lags 0..n-1 lie within the half spectrum (size >= 2 n).
  std::vector<double> gamma(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) gamma[static_cast<std::size_t>(k)] = spectrum[static_cast<std::size_t>(k)].real() / size / n;
  return gamma;
}

// posterior's .ess (Vehtari et al. 2021, eqs. 10-13; Stan's ess) on `chains` as given (split
// or not): m chains of n >= 3 finite draws.
double EssOfChains(const ChainDraws& chains) {
  const int m = static_cast<int>(chains.size());
  const int n = static_cast<int>(chains[0].size());
  if (n < 3 || !AllFinite(chains)) return kNaN;
  const std::vector<double> pooled = Pooled(chains);
  const auto [lowest, highest] = std::minmax_element(pooled.begin(), pooled.end());
  // All draws equal (a stuck chain): the information of one draw (posterior returns NA here).
  if (*lowest == *highest) return 1.0;

  std::vector<double> acov_mean(static_cast<std::size_t>(n), 0.0);
  std::vector<double> chain_means;
  for (const std::vector<double>& chain : chains) {
    const std::vector<double> acov = Autocovariances(chain);
    for (int k = 0; k < n; ++k) acov_mean[static_cast<std::size_t>(k)] += acov[static_cast<std::size_t>(k)] / m;
    chain_means.push_back(Mean(chain));
  }
  // W, the mean within-chain variance, and var+ = (n - 1)/n W + B/n (eq. 3).
  const double mean_var = acov_mean[0] * n / (n - 1.0);
  double var_plus = mean_var * (n - 1.0) / n;
  if (m > 1) var_plus += Variance(chain_means);
  auto rho = [&](int k) { return 1.0 - (mean_var - acov_mean[static_cast<std::size_t>(k)]) / var_plus; };

  // Geyer's initial positive sequence over pairs (rho_t, rho_t+1), t even, up to lag n - 3.
  std::vector<double> rho_hat(static_cast<std::size_t>(n), 0.0);
  double rho_even = 1.0;
  double rho_odd = rho(1);
  rho_hat[0] = rho_even;
  rho_hat[1] = rho_odd;
  int t = 0;
  while (t < n - 5 && !std::isnan(rho_even + rho_odd) && rho_even + rho_odd > 0.0) {
    t += 2;
    rho_even = rho(t);
    rho_odd = rho(t + 1);
    if (rho_even + rho_odd >= 0.0) {
      rho_hat[static_cast<std::size_t>(t)] = rho_even;
      rho_hat[static_cast<std::size_t>(t + 1)] = rho_odd;
    }
  }
  const int max_t = t;
  // The even half of the first non-positive pair (the "improved estimate" for antithetic
  // chains, Vehtari et al. 2021, p. 8).
  if (rho_even > 0.0) rho_hat[static_cast<std::size_t>(max_t)] = rho_even;
  // Geyer's initial monotone sequence: a pair larger than its predecessor takes its value.
  for (int s = 2; s <= max_t - 2; s += 2) {
    const double previous = rho_hat[static_cast<std::size_t>(s - 2)] + rho_hat[static_cast<std::size_t>(s - 1)];
    if (rho_hat[static_cast<std::size_t>(s)] + rho_hat[static_cast<std::size_t>(s + 1)] > previous) {
      rho_hat[static_cast<std::size_t>(s)] = previous / 2.0;
      rho_hat[static_cast<std::size_t>(s + 1)] = previous / 2.0;
    }
  }
  // tau = -1 + 2 sum_{k < max_t} rho_k + rho_max_t. When no pair beyond the first was formed
  // (max_t = 0: n <= 5) posterior's R (sum(rho[1:0]) is rho_0) and Stan's C++ both give
  // tau = 2; kept so that the figures agree with theirs.
  double tau = -1.0 + rho_hat[static_cast<std::size_t>(max_t)];
  for (int k = 0; k < max_t; ++k) tau += 2.0 * rho_hat[static_cast<std::size_t>(k)];
  if (max_t == 0) tau = 2.0;
  const double total = static_cast<double>(m) * n;
  // Caps the ESS at total log10(total) against antithetic blow-ups, as Stan and posterior do.
  tau = std::max(tau, 1.0 / std::log10(total));
  return total / tau;
}

// Split-free R-hat of `chains` (m >= 2 chains of n >= 2 draws): sqrt((B/W + n - 1) / n) with
// B = n var(chain means), W the mean of the chains' unbiased variances (BDA3 eq. 11.4 on the
// chains given; posterior's .rhat).
double RhatOfChains(const ChainDraws& chains) {
  const double n = static_cast<double>(chains[0].size());
  if (chains.size() < 2 || n < 2) return kNaN;
  std::vector<double> means;
  double within = 0.0;
  for (const std::vector<double>& chain : chains) {
    means.push_back(Mean(chain));
    within += Variance(chain) / static_cast<double>(chains.size());
  }
  const double between = n * Variance(means);
  return std::sqrt((between / within + n - 1.0) / n);
}

// ESS of the indicator x <= q_p over the split chains, q_p the pooled draws' p quantile
// (posterior's .ess_quantile).
double QuantileEss(const ChainDraws& draws, const std::vector<double>& sorted, double p) {
  const double q = SortedQuantile(sorted, p);
  ChainDraws indicator = draws;
  for (std::vector<double>& chain : indicator)
    for (double& x : chain) x = x <= q ? 1.0 : 0.0;
  return EssOfChains(Split(indicator));
}

}  // namespace

std::vector<double> Autocorrelation(const std::vector<double>& x, int max_lag) {
  const int n = static_cast<int>(x.size());
  if (n == 0 || max_lag < 0) return {};
  const int lags = std::min(max_lag, n - 1) + 1;
  for (double v : x)
    if (!std::isfinite(v)) return std::vector<double>(static_cast<std::size_t>(lags), kNaN);
  std::vector<double> acov = Autocovariances(x);
  acov.resize(static_cast<std::size_t>(lags));
  const double variance = acov[0];
  // A constant chain: rho_0 = 1 by definition, and no correlation to speak of elsewhere.
  if (!(variance > 0.0)) {
    std::fill(acov.begin(), acov.end(), 0.0);
    acov[0] = 1.0;
    return acov;
  }
  for (double& g : acov) g /= variance;
  acov[0] = 1.0;
  return acov;
}

double EffectiveSampleSize(const ChainDraws& draws) {
  if (!Rectangular(draws) || draws[0].size() < 2) return kNaN;
  return EssOfChains(Split(draws));
}

ParameterDiagnostics DiagnoseParameter(const ChainDraws& draws) {
  ParameterDiagnostics result{kNaN, kNaN, kNaN, kNaN, kNaN, kNaN};
  if (!Rectangular(draws) || draws[0].size() < 4 || !AllFinite(draws)) return result;
  std::vector<double> pooled = Pooled(draws);
  result.mean = Mean(pooled);
  result.sd = std::sqrt(Variance(pooled));
  std::sort(pooled.begin(), pooled.end());

  const ChainDraws split = Split(draws);
  const ChainDraws bulk_scores = NormalScores(split);
  const double rhat_bulk = RhatOfChains(bulk_scores);
  // Folded about the median of all draws, then split (posterior's rhat; Stan folds the split
  // draws about their median, which differs only for an odd n).
  const double median = SortedQuantile(pooled, 0.5);
  ChainDraws folded = draws;
  for (std::vector<double>& chain : folded)
    for (double& x : chain) x = std::abs(x - median);
  const double rhat_tail = RhatOfChains(NormalScores(Split(folded)));
  result.rhat = std::isnan(rhat_bulk) || std::isnan(rhat_tail) ? kNaN : std::max(rhat_bulk, rhat_tail);

  result.ess_bulk = EssOfChains(bulk_scores);
  const double ess_05 = QuantileEss(draws, pooled, 0.05);
  const double ess_95 = QuantileEss(draws, pooled, 0.95);
  result.ess_tail = std::isnan(ess_05) ? ess_95 : std::isnan(ess_95) ? ess_05 : std::min(ess_05, ess_95);
  result.mcse_mean = result.sd / std::sqrt(EffectiveSampleSize(draws));
  return result;
}

}  // namespace bps
