// The resampling schemes (SPEC.md 6 item 5): each must give particle i N W_i copies in
// expectation, return sorted in-range ancestors, and keep the structural guarantees of its kind:
//   multinomial: the counts are Multinomial(N, W), so Var(count_i) = N W_i (1 - W_i);
//   residual:    at least floor(N W_i) copies of particle i;
//   stratified:  one uniform per stratum [m/N, (m+1)/N), so the number of ancestors <= i is
//                floor(N c_i) or floor(N c_i) + 1, c_i = W_1 + ... + W_i, and a single count is
//                within [floor(N W_i) - 1, ceil(N W_i) + 1];
//   systematic:  equally spaced points (m + U)/N, so additionally every count is floor(N W_i)
//                or ceil(N W_i).

#include <QTest>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "filters/resampling.h"
#include "support/statistics.h"

namespace bps {
namespace {

const Resampling kSchemes[] = {Resampling::kMultinomial, Resampling::kSystematic,
                               Resampling::kStratified, Resampling::kResidual};

// Weights with very unequal sizes (one above 3/N, several below 1/N, one zero) so that the
// residual scheme has both a deterministic and a random part and floor/ceil bounds bite.
std::vector<double> UnequalWeights() {
  std::vector<double> w = {0.31, 0.004, 0.07, 0.0, 0.113, 0.052, 0.19, 0.021, 0.0835, 0.1565};
  double total = 0.0;
  for (double x : w) total += x;
  for (double& x : w) x /= total;
  return w;
}

std::vector<int> Counts(const std::vector<int>& ancestors, int n) {
  std::vector<int> counts(n, 0);
  for (int a : ancestors) ++counts[a];
  return counts;
}

// Slack for floor/ceil comparisons: N c_i is computed here and in the scheme by different
// summation orders, so values within rounding of an integer may land on either side.
constexpr double kRounding = 1e-9;

// The inversion as a plain merge, the definition the fast one must reproduce exactly: point m
// goes to the first particle i (from point m - 1's) with u[m] < W_0 + ... + W_i, the sums
// formed in index order; the last particle takes every remaining point.
std::vector<int> DirectInversion(const std::vector<double>& weights, const std::vector<double>& u) {
  const int n = static_cast<int>(weights.size());
  std::vector<int> ancestors;
  int i = 0;
  double cumulative = weights[0];
  for (double point : u) {
    while (i < n - 1 && !(point < cumulative)) cumulative += weights[++i];
    ancestors.push_back(i);
  }
  return ancestors;
}

}  // namespace

class ResamplingTest : public QObject {
  Q_OBJECT

 private slots:
  void namesRoundTrip();
  void expectedCountsAreNW_data();
  void expectedCountsAreNW();
  void ancestorsSortedAndInRange();
  void degenerateWeightsCopyOneParticle();
  void multinomialCountVariance();
  void structuralGuarantees();
  void uniformWeightsUnderLowVarianceSchemesKeepEveryParticle();
  void inversionMatchesTheDirectMerge();
};

void ResamplingTest::namesRoundTrip() {
  for (Resampling scheme : kSchemes) {
    const std::optional<Resampling> parsed = ParseResampling(ResamplingName(scheme));
    QVERIFY(parsed.has_value());
    QCOMPARE(static_cast<int>(*parsed), static_cast<int>(scheme));
  }
  QVERIFY(!ParseResampling("Multinomial").has_value());
  QVERIFY(!ParseResampling("").has_value());
}

void ResamplingTest::expectedCountsAreNW_data() {
  QTest::addColumn<int>("scheme");
  QTest::addColumn<int>("particles");
  for (Resampling scheme : kSchemes) {
    for (int n : {10, 37}) {
      QTest::newRow((ResamplingName(scheme) + " N=" + std::to_string(n)).c_str())
          << static_cast<int>(scheme) << n;
    }
  }
}

void ResamplingTest::expectedCountsAreNW() {
  QFETCH(int, scheme);
  QFETCH(int, particles);
  // N = 10: the hand-made unequal weights; N = 37: random weights (fixed seed), so N W_i has
  // arbitrary fractional parts.
  std::vector<double> weights = UnequalWeights();
  if (particles != 10) {
    Rng weight_rng(2024);
    weights.resize(particles);
    double total = 0.0;
    for (double& w : weights) {
      const double u = Uniform01(weight_rng);
      // Skewed (many small weights, a few large) but no N W_i below about 0.1, so every
      // particle is drawn often enough in 20,000 repetitions for its sample sd to be estimated.
      w = 0.05 + u * u * u;
      total += w;
    }
    for (double& w : weights) w /= total;
  }
  const int repetitions = 20000;
  Rng rng(31 + scheme);
  std::vector<std::vector<double>> counts(particles, std::vector<double>(repetitions));
  std::vector<int> ancestors;
  for (int r = 0; r < repetitions; ++r) {
    Resample(static_cast<Resampling>(scheme), weights, rng, ancestors);
    const std::vector<int> c = Counts(ancestors, particles);
    for (int i = 0; i < particles; ++i) counts[i][r] = c[i];
  }
  for (int i = 0; i < particles; ++i) {
    const testing::SampleMoments moments = testing::Moments(counts[i]);
    const double expected = particles * weights[i];
    if (moments.sd == 0.0) {
      // A deterministic count (here: a zero weight) must be exactly N W_i.
      QVERIFY2(std::abs(moments.mean - expected) < kRounding,
               qPrintable(QString::asprintf("particle %d: count %.6f, N W = %.6f", i,
                                            moments.mean, expected)));
      continue;
    }
    // Unbiased counts: the mean over iid repetitions is within 4 SE (SE = sd / sqrt(reps)).
    QVERIFY2(std::abs(moments.mean - expected) < 4.0 * moments.standard_error,
             qPrintable(QString::asprintf("particle %d: mean count %.5f, N W = %.5f, 4 SE %.5f",
                                          i, moments.mean, expected,
                                          4.0 * moments.standard_error)));
  }
}

void ResamplingTest::ancestorsSortedAndInRange() {
  Rng rng(8);
  for (Resampling scheme : kSchemes) {
    for (int n : {1, 2, 3, 8, 13, 100, 1000}) {
      for (int r = 0; r < 20; ++r) {
        std::vector<double> weights(n);
        double total = 0.0;
        for (double& w : weights) {
          w = -std::log1p(-Uniform01(rng));
          total += w;
        }
        for (double& w : weights) w /= total;
        std::vector<int> ancestors = {-5, 7};  // stale contents must be replaced
        Resample(scheme, weights, rng, ancestors);
        QCOMPARE(static_cast<int>(ancestors.size()), n);
        for (int m = 0; m < n; ++m) {
          QVERIFY(ancestors[m] >= 0 && ancestors[m] < n);
          if (m > 0) QVERIFY(ancestors[m - 1] <= ancestors[m]);
        }
      }
    }
  }
}

void ResamplingTest::degenerateWeightsCopyOneParticle() {
  Rng rng(9);
  for (Resampling scheme : kSchemes) {
    for (int n : {1, 5, 64}) {
      for (int hot : {0, n / 2, n - 1}) {
        std::vector<double> weights(n, 0.0);
        weights[hot] = 1.0;
        std::vector<int> ancestors;
        for (int r = 0; r < 50; ++r) {
          Resample(scheme, weights, rng, ancestors);
          QCOMPARE(static_cast<int>(ancestors.size()), n);
          for (int a : ancestors) QCOMPARE(a, hot);
        }
      }
    }
  }
}

void ResamplingTest::multinomialCountVariance() {
  // Multinomial resampling draws N iid ancestors: Var(count_i) = N W_i (1 - W_i). The sample
  // variance over reps is within 4 of its standard errors sqrt((m4 - v^2) / reps).
  const std::vector<double> weights = UnequalWeights();
  const int n = static_cast<int>(weights.size());
  const int repetitions = 20000;
  Rng rng(12);
  std::vector<std::vector<double>> counts(n, std::vector<double>(repetitions));
  std::vector<int> ancestors;
  for (int r = 0; r < repetitions; ++r) {
    Resample(Resampling::kMultinomial, weights, rng, ancestors);
    const std::vector<int> c = Counts(ancestors, n);
    for (int i = 0; i < n; ++i) counts[i][r] = c[i];
  }
  for (int i = 0; i < n; ++i) {
    if (weights[i] == 0.0) continue;
    const double expected = n * weights[i] * (1.0 - weights[i]);
    const double variance = testing::Moments(counts[i]).variance;
    const double se = testing::VarianceStandardError(counts[i]);
    QVERIFY2(std::abs(variance - expected) < 4.0 * se,
             qPrintable(QString::asprintf("particle %d: Var %.5f, expected %.5f, 4 SE %.5f", i,
                                          variance, expected, 4.0 * se)));
  }
}

void ResamplingTest::structuralGuarantees() {
  Rng rng(13);
  for (int n : {10, 37, 200}) {
    for (int r = 0; r < 200; ++r) {
      std::vector<double> weights(n);
      double total = 0.0;
      for (double& w : weights) {
        const double u = Uniform01(rng);
        w = u * u;
        total += w;
      }
      for (double& w : weights) w /= total;
      std::vector<double> cumulative(n);
      double running = 0.0;
      for (int i = 0; i < n; ++i) cumulative[i] = (running += weights[i]);

      for (Resampling scheme : kSchemes) {
        std::vector<int> ancestors;
        Resample(scheme, weights, rng, ancestors);
        const std::vector<int> counts = Counts(ancestors, n);
        int at_most_i = 0;
        for (int i = 0; i < n; ++i) {
          const double expected = n * weights[i];
          at_most_i += counts[i];
          const std::string where = ResamplingName(scheme) + " particle " + std::to_string(i);
          if (scheme == Resampling::kResidual) {
            QVERIFY2(counts[i] >= std::floor(expected - kRounding), where.c_str());
          }
          if (scheme == Resampling::kSystematic) {
            QVERIFY2(counts[i] >= std::floor(expected - kRounding) &&
                         counts[i] <= std::ceil(expected + kRounding),
                     where.c_str());
          }
          if (scheme == Resampling::kSystematic || scheme == Resampling::kStratified) {
            const double scaled = n * cumulative[i];
            QVERIFY2(at_most_i >= std::floor(scaled - kRounding) &&
                         at_most_i <= std::floor(scaled + kRounding) + 1,
                     where.c_str());
            QVERIFY2(counts[i] >= std::floor(expected - kRounding) - 1 &&
                         counts[i] <= std::ceil(expected + kRounding) + 1,
                     where.c_str());
          }
        }
      }
    }
  }
}

void ResamplingTest::uniformWeightsUnderLowVarianceSchemesKeepEveryParticle() {
  // With W_i = 1/N systematic and residual resampling are the identity (N W_i = 1 exactly);
  // stratified keeps every particle at most twice.
  Rng rng(14);
  for (int n : {4, 64, 1000}) {
    const std::vector<double> weights(n, 1.0 / n);
    std::vector<int> ancestors;
    for (Resampling scheme : {Resampling::kSystematic, Resampling::kResidual}) {
      for (int r = 0; r < 20; ++r) {
        Resample(scheme, weights, rng, ancestors);
        for (int m = 0; m < n; ++m) QCOMPARE(ancestors[m], m);
      }
    }
    for (int r = 0; r < 20; ++r) {
      Resample(Resampling::kStratified, weights, rng, ancestors);
      const std::vector<int> counts = Counts(ancestors, n);
      for (int c : counts) QVERIFY(c <= 2);
    }
  }
}

void ResamplingTest::inversionMatchesTheDirectMerge() {
  // Systematic and stratified points can be recomputed from a copy of the generator, so their
  // ancestors must equal the direct merge's exactly, on weights with zeros at either end and in
  // runs, one particle holding everything, sums short of 1 by rounding, and many particles
  // taking several points each (where the fast inversion moves past whole windows at once).
  Rng weight_rng(31);
  std::vector<std::vector<double>> cases = {
      UnequalWeights(), {1.0}, {0.0, 0.0, 1.0}, {1.0, 0.0, 0.0}, {0.5, 0.0, 0.0, 0.0, 0.0, 0.5},
      {0.1, 0.2, 0.3, 0.4 - 1e-15}, {0.25, 0.25, 0.25, 0.25}, std::vector<double>(8, 0.125)};
  for (int n : {3, 13, 100, 1000}) {
    std::vector<double> w(n);
    double total = 0.0;
    for (int i = 0; i < n; ++i) {
      // Every fifth particle weightless, the others spread over two orders of magnitude.
      w[i] = i % 5 == 0 ? 0.0 : std::exp(4.6 * Uniform01(weight_rng));
      total += w[i];
    }
    for (double& x : w) x /= total;
    cases.push_back(w);
  }
  for (const std::vector<double>& weights : cases) {
    const int n = static_cast<int>(weights.size());
    for (Resampling scheme : {Resampling::kSystematic, Resampling::kStratified}) {
      for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        Rng rng(seed), copy(seed);
        std::vector<int> ancestors;
        Resample(scheme, weights, rng, ancestors);
        std::vector<double> u(n);
        const double offset = Uniform01(copy);
        for (int m = 0; m < n; ++m) {
          u[m] = (m + (scheme == Resampling::kSystematic ? offset
                                                         : (m == 0 ? offset : Uniform01(copy)))) /
                 n;
        }
        QVERIFY2(ancestors == DirectInversion(weights, u),
                 qPrintable(QString("%1, n = %2, seed %3")
                                .arg(QString::fromStdString(ResamplingName(scheme)))
                                .arg(n)
                                .arg(seed)));
      }
    }
    // Points exactly on the cumulative sums (uniform 0 with equal weights puts u[m] = m / n on
    // W_0 + ... + W_(m-1)): a point on a sum belongs to the next particle. Sorted systematic
    // resampling takes its uniform as given; keys in index order keep the particles' order.
    std::vector<double> keys(n);
    for (int i = 0; i < n; ++i) keys[i] = i;
    for (double uniform : {0.0, 0.5, 0.999}) {
      std::vector<int> ancestors;
      ResampleSortedSystematic(weights, keys, uniform, ancestors);
      std::vector<double> u(n);
      for (int m = 0; m < n; ++m) u[m] = (m + uniform) / n;
      QVERIFY2(ancestors == DirectInversion(weights, u),
               qPrintable(QString("sorted systematic, n = %1, uniform %2").arg(n).arg(uniform)));
    }
  }
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::ResamplingTest)
#include "resampling_test.moc"
