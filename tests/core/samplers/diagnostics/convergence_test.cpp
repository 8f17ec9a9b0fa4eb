// Convergence diagnostics (issue 12, points 3 and 7): the FFT autocorrelation against the direct
// sums, the single-chain ESS unchanged by the FFT, the multi-chain ESS of AR(1) chains against
// theory, R-hat on mixed, shifted and rescaled chains, a hand-computed 2 x 8 example, the
// figures posterior (R) gives for Stan's 4-chain bernoulli example, and bad input.
//
// For a stationary AR(1) chain x_t = rho x_{t-1} + sqrt(1 - rho^2) e_t the lag-k autocorrelation
// is rho^k, tau = (1 + rho) / (1 - rho), and the ESS of N draws is N (1 - rho) / (1 + rho).

#include <QTest>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "rollout/random.h"
#include "samplers/chain_summary.h"
#include "samplers/diagnostics/ar1_chain.h"
#include "samplers/diagnostics/convergence.h"
#include "samplers/diagnostics/direct_ess.h"

namespace bps {
namespace {

ChainDraws IidChains(int chains, int n, Rng& rng) {
  ChainDraws draws(chains, std::vector<double>(n));
  for (std::vector<double>& chain : draws)
    for (double& x : chain) x = StandardNormal(rng);
  return draws;
}

// rho_k = sum_i c_i c_{i+k} / sum_i c_i^2, the direct O(n^2) sums.
std::vector<double> DirectAutocorrelation(const std::vector<double>& x) {
  const int n = static_cast<int>(x.size());
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= n;
  std::vector<double> gamma(n, 0.0);
  for (int k = 0; k < n; ++k)
    for (int i = 0; i + k < n; ++i) gamma[k] += (x[i] - mean) * (x[i + k] - mean);
  for (int k = n - 1; k >= 0; --k) gamma[k] /= gamma[0];
  return gamma;
}

// Plain split R-hat of BDA3 (Gelman et al. 2013, section 11.4, eqs. 11.2-11.4): each chain
// halved, B = n/(m-1) sum (mean_j - mean)^2, W = mean of the halves' s_j^2,
// var+ = (n-1)/n W + B/n, R-hat = sqrt(var+ / W). Written out here independently of the core.
double Bda3SplitRhat(const ChainDraws& draws) {
  ChainDraws halves;
  for (const std::vector<double>& chain : draws) {
    const std::size_t half = chain.size() / 2;
    halves.emplace_back(chain.begin(), chain.begin() + half);
    halves.emplace_back(chain.end() - half, chain.end());
  }
  const double m = halves.size();
  const double n = halves[0].size();
  std::vector<double> means;
  double grand = 0.0;
  for (const std::vector<double>& h : halves) {
    double s = 0.0;
    for (double x : h) s += x;
    means.push_back(s / n);
    grand += s / n / m;
  }
  double b = 0.0;
  for (double mean : means) b += (mean - grand) * (mean - grand);
  b *= n / (m - 1.0);
  double w = 0.0;
  for (std::size_t j = 0; j < halves.size(); ++j) {
    double s2 = 0.0;
    for (double x : halves[j]) s2 += (x - means[j]) * (x - means[j]);
    w += s2 / (n - 1.0) / m;
  }
  const double var_plus = (n - 1.0) / n * w + b / n;
  return std::sqrt(var_plus / w);
}

// Phi^-1(p) by bisection on Phi(z) = erfc(-z / sqrt 2) / 2 (independent of the core's Boost
// quantile); 200 halvings of [-40, 40] reach the double's resolution.
double InverseNormal(double p) {
  double lo = -40.0, hi = 40.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Blom's scores of the average ranks by counting (O(S^2), no sort): r = 1 + #{y < x} +
// (#{y == x} - 1) / 2.
ChainDraws BlomScores(const ChainDraws& draws) {
  std::vector<double> all;
  for (const std::vector<double>& c : draws) all.insert(all.end(), c.begin(), c.end());
  const double s = all.size();
  ChainDraws z = draws;
  for (std::vector<double>& chain : z)
    for (double& x : chain) {
      double below = 0.0, equal = 0.0;
      for (double y : all) {
        below += y < x;
        equal += y == x;
      }
      x = InverseNormal((1.0 + below + (equal - 1.0) / 2.0 - 0.375) / (s + 0.25));
    }
  return z;
}

bool AllNaN(const ParameterDiagnostics& d) {
  return std::isnan(d.rhat) && std::isnan(d.ess_bulk) && std::isnan(d.ess_tail) &&
         std::isnan(d.mean) && std::isnan(d.sd) && std::isnan(d.mcse_mean);
}

// Relative sd of an ESS estimate from N draws whose Geyer sequence stops near lag 3 tau:
// sqrt(2 (2M + 1) / N), M = 3 tau (Sokal's estimate for a window of M lags).
double EssRelativeSd(double rho, double total) {
  const double tau = (1.0 + rho) / (1.0 - rho);
  return std::sqrt(2.0 * (2.0 * 3.0 * tau + 1.0) / total);
}

}  // namespace

class ConvergenceTest : public QObject {
  Q_OBJECT

 private slots:
  void autocorrelationEqualsDirectSums();
  void autocorrelationEdgeCases();
  void singleChainEssUnchangedByFft();
  void ar1EssMatchesTheory_data();
  void ar1EssMatchesTheory();
  void rhatOfMixedChainsIsOne();
  void rhatFlagsAShiftedChain();
  void tailRhatFlagsUnequalScales();
  void handComputedTwoChainExample();
  void stanBernoulliExampleMatchesPosterior();
  void constantDraws();
  void badInputGivesNaN();
};

void ConvergenceTest::autocorrelationEqualsDirectSums() {
  // Lengths: a power of two, a prime (kissfft's generic radix after padding), tiny ones.
  Rng rng(11);
  for (int n : {2, 3, 7, 64, 997, 2000}) {
    std::vector<double> x(n);
    for (double& v : x) v = 5.0 + 2.0 * StandardNormal(rng);  // an offset: centring matters
    const std::vector<double> fft = Autocorrelation(x, n - 1);
    const std::vector<double> direct = DirectAutocorrelation(x);
    QCOMPARE(static_cast<int>(fft.size()), n);
    double worst = 0.0;
    for (int k = 0; k < n; ++k) worst = std::max(worst, std::abs(fft[k] - direct[k]));
    // |rho_k| <= 1; FFT rounding is O(eps log n) relative to rho_0 = 1, ~1e-15 here.
    QVERIFY2(worst < 1e-12, qPrintable(QString::asprintf("n %d: max |diff| %.3g", n, worst)));
  }
}

void ConvergenceTest::autocorrelationEdgeCases() {
  const std::vector<double> x = {1.0, 2.0, 4.0, 3.0, 0.0};
  QCOMPARE(static_cast<int>(Autocorrelation(x, 2).size()), 3);    // lags 0, 1, 2
  QCOMPARE(static_cast<int>(Autocorrelation(x, 100).size()), 5);  // clamped to n - 1
  QCOMPARE(Autocorrelation(x, 0), std::vector<double>{1.0});
  QVERIFY(Autocorrelation({}, 3).empty());
  QVERIFY(Autocorrelation(x, -1).empty());
  const std::vector<double> constant = Autocorrelation(std::vector<double>(10, 3.5), 9);
  QCOMPARE(constant[0], 1.0);
  for (int k = 1; k < 10; ++k) QCOMPARE(constant[k], 0.0);
  const std::vector<double> bad = Autocorrelation({1.0, NAN, 2.0}, 2);
  QCOMPARE(static_cast<int>(bad.size()), 3);
  for (double r : bad) QVERIFY(std::isnan(r));
}

void ConvergenceTest::singleChainEssUnchangedByFft() {
  // summary.json's "ess" is pinned to a relative 1e-12 (tests/app/pinned_outputs_test.cpp); the
  // FFT changes the autocorrelations by ~1e-15, far below that, unless a Geyer pair sits
  // within rounding of 0 (it does not for these seeds).
  Rng rng(12);
  for (double rho : {0.0, 0.5, 0.9, 0.99}) {
    for (int n : {4, 5, 101, 5000}) {
      const std::vector<double> chain = Ar1Chain(rho, n, rng);
      const double old_ess = DirectEffectiveSampleSize(chain);
      const double new_ess = EffectiveSampleSize(chain);
      QVERIFY2(std::abs(new_ess / old_ess - 1.0) < 1e-12,
               qPrintable(QString::asprintf("rho %.2f n %d: %.17g vs %.17g", rho, n, new_ess, old_ess)));
    }
  }
  // A sticky chain (PMMH-like: each value held for 50 steps) and a stuck one.
  std::vector<double> sticky(3000);
  double value = 0.0;
  for (int t = 0; t < 3000; ++t) {
    if (t % 50 == 0) value = StandardNormal(rng);
    sticky[t] = value;
  }
  QVERIFY(std::abs(EffectiveSampleSize(sticky) / DirectEffectiveSampleSize(sticky) - 1.0) < 1e-12);
  QCOMPARE(EffectiveSampleSize(std::vector<double>(100, 2.0)), 1.0);
  QCOMPARE(EffectiveSampleSize(std::vector<double>{1.0, 2.0, 3.0}), 3.0);
}

void ConvergenceTest::ar1EssMatchesTheory_data() {
  QTest::addColumn<double>("rho");
  QTest::addColumn<int>("chains");
  QTest::newRow("rho=0.5, 1 chain") << 0.5 << 1;
  QTest::newRow("rho=0.9, 1 chain") << 0.9 << 1;
  QTest::newRow("rho=0.5, 4 chains") << 0.5 << 4;
  QTest::newRow("rho=0.9, 4 chains") << 0.9 << 4;
}

void ConvergenceTest::ar1EssMatchesTheory() {
  QFETCH(double, rho);
  QFETCH(int, chains);
  const int total = 100000;
  const int n = total / chains;
  const double theory = total * (1.0 - rho) / (1.0 + rho);
  // 4 sd of the estimate (EssRelativeSd): rho = 0.5: 7.8%, rho = 0.9: 19%.
  const double tolerance = 4.0 * EssRelativeSd(rho, total);
  for (std::uint64_t seed : {31u, 32u, 33u}) {
    Rng rng(seed);
    ChainDraws draws;
    for (int c = 0; c < chains; ++c) draws.push_back(Ar1Chain(rho, n, rng));
    const double ess = EffectiveSampleSize(draws);
    const ParameterDiagnostics d = DiagnoseParameter(draws);
    qInfo("rho %.1f, %d chains, seed %d: ESS %.1f, bulk %.1f, tail %.1f, theory %.1f, R-hat %.4f",
          rho, chains, static_cast<int>(seed), ess, d.ess_bulk, d.ess_tail, theory, d.rhat);
    QVERIFY2(std::abs(ess / theory - 1.0) < tolerance,
             qPrintable(QString::asprintf("ESS %.1f, theory %.1f", ess, theory)));
    // Ranks of a Gaussian chain are a monotone map of it: the bulk ESS estimates the same
    // autocorrelation time (to the same 4 sd).
    QVERIFY2(std::abs(d.ess_bulk / theory - 1.0) < tolerance,
             qPrintable(QString::asprintf("bulk ESS %.1f, theory %.1f", d.ess_bulk, theory)));
    // mcse_mean is sd / sqrt(ESS) by definition.
    QVERIFY(std::abs(d.mcse_mean - d.sd / std::sqrt(ess)) < 1e-12 * d.mcse_mean);
    QVERIFY2(d.rhat < 1.01, qPrintable(QString::number(d.rhat)));
  }
}

void ConvergenceTest::rhatOfMixedChainsIsOne() {
  // 4 iid chains of 1000: R-hat - 1 ~ (F - 1) / (2 n) with F the between/within ratio of 8
  // half-chains (sd sqrt(2/7) ~ 0.53) and n = 500, so its sd is ~5e-4: 1.01 is ~20 sd away and
  // the lower bound sqrt((n - 1)/n) is deterministic. The bulk ESS of iid draws is ~ 4000
  // (its relative sd sqrt(2 (2M + 1) / N) ~ 6% at M ~ 3, N = 4000; 25% is 4 sd).
  for (std::uint64_t seed : {41u, 42u, 43u, 44u}) {
    Rng rng(seed);
    const ParameterDiagnostics d = DiagnoseParameter(IidChains(4, 1000, rng));
    qInfo("iid seed %d: R-hat %.5f, bulk %.0f, tail %.0f", static_cast<int>(seed), d.rhat,
          d.ess_bulk, d.ess_tail);
    QVERIFY2(d.rhat < 1.01, qPrintable(QString::number(d.rhat)));
    QVERIFY(d.rhat >= std::sqrt(499.0 / 500.0));
    QVERIFY2(std::abs(d.ess_bulk / 4000.0 - 1.0) < 0.25, qPrintable(QString::number(d.ess_bulk)));
    QVERIFY2(std::abs(d.ess_tail / 4000.0 - 1.0) < 0.25, qPrintable(QString::number(d.ess_tail)));
  }
}

void ConvergenceTest::rhatFlagsAShiftedChain() {
  // One chain of four shifted by 3 sd: the pooled ranks separate it; R-hat is far above 1.01
  // (the plain split R-hat is sqrt(1 + B/W) ~ sqrt(1 + 9 * 3/16) ~ 1.6).
  Rng rng(51);
  ChainDraws draws = IidChains(4, 1000, rng);
  for (double& x : draws[3]) x += 3.0;
  const ParameterDiagnostics d = DiagnoseParameter(draws);
  qInfo("shifted: R-hat %.4f (BDA3 split %.4f)", d.rhat, Bda3SplitRhat(draws));
  QVERIFY2(d.rhat > 1.2, qPrintable(QString::number(d.rhat)));
}

void ConvergenceTest::tailRhatFlagsUnequalScales() {
  // Equal means, one chain's sd 3 instead of 1: the chain means agree, so the plain split
  // R-hat stays ~1 (it is < 1.01 as in rhatOfMixedChainsIsOne, the shifted means' spread being
  // as for iid draws), but the folded draws |x - median| have a 3x larger mean in that chain
  // and the tail R-hat exceeds 1.01 by far.
  Rng rng(61);
  ChainDraws draws = IidChains(4, 1000, rng);
  for (double& x : draws[2]) x *= 3.0;
  const ParameterDiagnostics d = DiagnoseParameter(draws);
  const double plain = Bda3SplitRhat(draws);
  qInfo("scaled: R-hat %.4f, BDA3 split %.4f", d.rhat, plain);
  QVERIFY2(plain < 1.01, qPrintable(QString::number(plain)));
  QVERIFY2(d.rhat > 1.05, qPrintable(QString::number(d.rhat)));
}

void ConvergenceTest::handComputedTwoChainExample() {
  // 2 chains x 8 draws (distinct values), the second drifting upward. Computed here
  // independently: ranks by counting, Blom scores by bisection on erfc, BDA3's split R-hat.
  const ChainDraws draws = {{0.3, -1.2, 0.8, 0.1, -0.4, 1.5, -0.9, 0.6},
                            {1.1, 0.9, 2.4, 1.7, 3.0, 2.2, 2.8, 3.6}};
  const ParameterDiagnostics d = DiagnoseParameter(draws);

  // BDA3's formula on the raw draws, worked by hand: half-chain means 0, 0.2, 1.525, 2.9,
  // B = 4 var(means) = 7.2373, W = 0.6640, R-hat = sqrt((3/4 W + B/4) / W) = 1.8641 (to 4
  // decimals, hence 5e-5). This checks the test's own formula before it is used below.
  QVERIFY(std::abs(Bda3SplitRhat(draws) - 1.8641) < 5e-5);
  const double bulk = Bda3SplitRhat(BlomScores(draws));
  std::vector<double> sorted;
  for (const auto& c : draws) sorted.insert(sorted.end(), c.begin(), c.end());
  std::sort(sorted.begin(), sorted.end());
  const double median = 0.5 * (sorted[7] + sorted[8]);  // 16 draws: the mean of the middle two
  ChainDraws folded = draws;
  for (auto& c : folded)
    for (double& x : c) x = std::abs(x - median);
  const double tail = Bda3SplitRhat(BlomScores(folded));
  qInfo("hand: bulk %.6f tail %.6f, core %.6f", bulk, tail, d.rhat);
  // Same formulas by other arithmetic (bisection to ~1e-16 vs Boost's quantile): rounding.
  QVERIFY2(std::abs(d.rhat - std::max(bulk, tail)) < 1e-12,
           qPrintable(QString::asprintf("%.17g vs %.17g", d.rhat, std::max(bulk, tail))));

  double mean = 0.0;
  for (double x : sorted) mean += x / 16.0;
  double ss = 0.0;
  for (double x : sorted) ss += (x - mean) * (x - mean);
  QVERIFY(std::abs(d.mean - mean) < 1e-15);
  QVERIFY(std::abs(d.sd - std::sqrt(ss / 15.0)) < 1e-14);
  // 4 half-chains of 4 draws: Geyer's sequence has no room past lag 1 (it runs to lag n - 3),
  // so posterior and Stan both take tau = 2: ESS = 16 / 2 = 8 for every ESS figure.
  QCOMPARE(d.ess_bulk, 8.0);
  QCOMPARE(d.ess_tail, 8.0);
  QCOMPARE(EffectiveSampleSize(draws), 8.0);
  QVERIFY(std::abs(d.mcse_mean - d.sd / std::sqrt(8.0)) < 1e-15);
}

void ConvergenceTest::stanBernoulliExampleMatchesPosterior() {
  // Stan's own unit tests (src/test/unit/analyze/mcmc/split_rank_normalized_{rhat,ess}_test.cpp,
  // mcse_test.cpp) give for these draws the figures of R's posterior package; the tolerance is
  // half a unit of the last digit they print.
  std::ifstream file(std::string(BPS_TEST_DATA_DIR) + "/diagnostics/stan_bernoulli_4_chains.csv");
  QVERIFY(file.good());
  ChainDraws lp(4), theta(4);
  std::string line;
  while (std::getline(file, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'c') continue;
    std::istringstream row(line);
    int chain = 0;
    char comma = 0;
    double a = 0.0, b = 0.0;
    row >> chain >> comma >> a >> comma >> b;
    QVERIFY(row && chain >= 1 && chain <= 4);
    lp[chain - 1].push_back(a);
    theta[chain - 1].push_back(b);
  }
  for (int c = 0; c < 4; ++c) QCOMPARE(static_cast<int>(theta[c].size()), 1000);
  const ParameterDiagnostics dl = DiagnoseParameter(lp);
  const ParameterDiagnostics dt = DiagnoseParameter(theta);
  qInfo("lp__: R-hat %.9f bulk %.4f tail %.4f mcse %.6f", dl.rhat, dl.ess_bulk, dl.ess_tail, dl.mcse_mean);
  qInfo("theta: R-hat %.9f bulk %.4f tail %.4f mcse %.6f", dt.rhat, dt.ess_bulk, dt.ess_tail, dt.mcse_mean);
  QVERIFY(std::abs(dl.rhat - 1.00073) < 5e-6);
  // Ours is 1.00678968, posterior's printed 1.006789 (cut rather than rounded, it seems; Stan's
  // own test allows 1e-5); 1e-6 is one unit.
  QVERIFY(std::abs(dt.rhat - 1.006789) < 1e-6);
  QVERIFY(std::abs(dl.ess_bulk - 1512.7684) < 5e-5);
  QVERIFY(std::abs(dl.ess_tail - 1591.9707) < 5e-5);
  QVERIFY(std::abs(dt.ess_bulk - 1407.5124) < 5e-5);
  QVERIFY(std::abs(dt.ess_tail - 1291.7131) < 5e-5);
  QVERIFY(std::abs(dl.mcse_mean - 0.02016) < 5e-6);
  QVERIFY(std::abs(dt.mcse_mean - 0.00323) < 5e-6);
  // CmdStan 2.35.0's stansummary (test_csv_files/cmdstan-2-35-0-stansummary.csv): mean and sd.
  QVERIFY(std::abs(dl.mean - -7.2867579275) < 5e-11);
  QVERIFY(std::abs(dl.sd - 0.738616062616) < 5e-13);
  QVERIFY(std::abs(dt.mean - 0.251297410482) < 5e-13);
  QVERIFY(std::abs(dt.sd - 0.121546686658) < 5e-13);
}

void ConvergenceTest::constantDraws() {
  // A stuck run: every draw equal. ESS 1 (one draw's information), R-hat NaN (0/0), sd 0.
  const ChainDraws stuck(4, std::vector<double>(200, 1.5));
  QCOMPARE(EffectiveSampleSize(stuck), 1.0);
  const ParameterDiagnostics d = DiagnoseParameter(stuck);
  QVERIFY(std::isnan(d.rhat));
  QCOMPARE(d.ess_bulk, 1.0);
  QCOMPARE(d.ess_tail, 1.0);
  QCOMPARE(d.mean, 1.5);
  QCOMPARE(d.sd, 0.0);
  QCOMPARE(d.mcse_mean, 0.0);
  // Chains stuck at different values: W = 0 < B, R-hat infinite, which flags them.
  ChainDraws apart = stuck;
  apart[1].assign(200, 2.5);
  // W is 0 up to the rounding of the chain means (an ulp), so R-hat is huge or infinite.
  const double rhat_apart = DiagnoseParameter(apart).rhat;
  qInfo("chains stuck apart: R-hat %g", rhat_apart);
  QVERIFY2(rhat_apart > 1e3, qPrintable(QString::number(rhat_apart)));
}

void ConvergenceTest::badInputGivesNaN() {
  Rng rng(71);
  const ChainDraws good = IidChains(2, 50, rng);
  QVERIFY(!std::isnan(DiagnoseParameter(good).rhat));

  QVERIFY(AllNaN(DiagnoseParameter({})));
  QVERIFY(AllNaN(DiagnoseParameter({{}})));
  QVERIFY(AllNaN(DiagnoseParameter({{1.0}})));
  QVERIFY(AllNaN(DiagnoseParameter({{1.0, 2.0, 3.0}, {2.0, 1.0, 0.0}})));  // 3 < 4 draws
  ChainDraws unequal = good;
  unequal[1].pop_back();
  QVERIFY(AllNaN(DiagnoseParameter(unequal)));
  ChainDraws with_nan = good;
  with_nan[0][7] = NAN;
  QVERIFY(AllNaN(DiagnoseParameter(with_nan)));
  ChainDraws with_inf = good;
  with_inf[1][0] = INFINITY;
  QVERIFY(AllNaN(DiagnoseParameter(with_inf)));

  QVERIFY(std::isnan(EffectiveSampleSize(ChainDraws{})));
  QVERIFY(std::isnan(EffectiveSampleSize(ChainDraws{{}})));
  QVERIFY(std::isnan(EffectiveSampleSize(ChainDraws{{1.0}})));
  QVERIFY(std::isnan(EffectiveSampleSize(unequal)));
  QVERIFY(std::isnan(EffectiveSampleSize(with_nan)));
  QVERIFY(std::isnan(EffectiveSampleSize(with_inf)));

  // 4 or 5 draws a chain: R-hat, mean and sd exist; the ESS needs 3 draws per half-chain.
  const ParameterDiagnostics few = DiagnoseParameter({{1.0, 2.0, 0.5, 3.0}, {2.0, 1.5, 0.0, 1.0}});
  QVERIFY(std::isfinite(few.rhat) && std::isfinite(few.mean) && std::isfinite(few.sd));
  QVERIFY(std::isnan(few.ess_bulk) && std::isnan(few.ess_tail) && std::isnan(few.mcse_mean));
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::ConvergenceTest)
#include "convergence_test.moc"
