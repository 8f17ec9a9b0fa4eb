// The effective sample size estimator and the chain summary (issue 2, point 4).
//
// For a stationary AR(1) chain x_t = rho x_{t-1} + sqrt(1 - rho^2) e_t the lag-k autocorrelation
// is rho^k, so the integrated autocorrelation time is tau = (1 + rho) / (1 - rho) and the
// theoretical ESS is n (1 - rho) / (1 + rho).

#include <QTest>

#include <cmath>
#include <vector>

#include "rollout/random.h"
#include "samplers/chain_summary.h"
#include "samplers/diagnostics/ar1_chain.h"
#include "support/statistics.h"

namespace bps {
class ChainSummaryTest : public QObject {
  Q_OBJECT

 private slots:
  void ar1EssMatchesTheory_data();
  void ar1EssMatchesTheory();
  void iidEssIsAboutN();
  void constantChainHasFiniteEss();
  void stickyChainEss();
  void summarizeDrawsUsesRowsFromFirst();
  void briefReportMentionsTheFigures();
};

void ChainSummaryTest::ar1EssMatchesTheory_data() {
  QTest::addColumn<double>("rho");
  QTest::addColumn<double>("tolerance");
  // The relative sd of an autocorrelation-time estimate truncated at lag M is about
  // sqrt(2 (2M + 1) / n) (Sokal's estimate; Geyer's sequence stops near M ~ 3 tau). rho = 0.9:
  // tau = 19, M ~ 60, sd ~ 5%, so 15% is 3 sd. rho = 0.5: tau = 3, M ~ 10, sd ~ 2%, so 8% is 4 sd.
  QTest::newRow("rho=0.9") << 0.9 << 0.15;
  QTest::newRow("rho=0.5") << 0.5 << 0.08;
}

void ChainSummaryTest::ar1EssMatchesTheory() {
  QFETCH(double, rho);
  QFETCH(double, tolerance);
  const int n = 100000;
  const double theory = n * (1.0 - rho) / (1.0 + rho);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const double ess = EffectiveSampleSize(Ar1Chain(rho, n, seed));
    qInfo("rho %.2f seed %d: ESS %.1f, theory %.1f", rho, static_cast<int>(seed), ess, theory);
    QVERIFY2(std::abs(ess / theory - 1.0) < tolerance,
             qPrintable(QString::asprintf("ESS %.1f, theory %.1f", ess, theory)));
  }
}

void ChainSummaryTest::iidEssIsAboutN() {
  // For iid draws tau = 1; the estimate adds 2 (rho_1 + a few pair sums), each estimated
  // autocorrelation having sd 1/sqrt(n) = 0.003 at n = 1e5, so |ESS/n - 1| has sd about 1.5%;
  // 6% is 4 sd.
  const int n = 100000;
  for (std::uint64_t seed : {4u, 5u, 6u}) {
    const double ess = EffectiveSampleSize(Ar1Chain(0.0, n, seed));
    QVERIFY2(std::abs(ess / n - 1.0) < 0.06, qPrintable(QString::number(ess)));
  }
}

void ChainSummaryTest::constantChainHasFiniteEss() {
  // Zero variance makes every autocorrelation 0/0; the estimator must still return a number
  // (chain_summary.h documents n), never NaN, so a summary of a stuck chain is printable.
  const std::vector<double> stuck(1000, 0.25);
  const double ess = EffectiveSampleSize(stuck);
  QVERIFY(std::isfinite(ess));
  QVERIFY(ess >= 1.0 && ess <= 1000.0);
}

void ChainSummaryTest::stickyChainEss() {
  // A chain that holds each value for L steps (a sticky MCMC chain), the values iid N(0, 1) and
  // the block boundaries at a random phase: rho_k = max(0, 1 - k/L), tau = L (sum over
  // k = -L..L of the triangle), ESS = n / L. The estimate's relative sd is about
  // sqrt(2 (2M + 1) / n) with M ~ 2L = 100 the truncation lag, 6% at n = 1e5; 20% is 3 sd.
  const int n = 100000;
  const int block = 50;
  Rng rng(21);
  std::vector<double> chain(n);
  const int phase = static_cast<int>(Uniform01(rng) * block);
  double value = StandardNormal(rng);
  for (int t = 0; t < n; ++t) {
    if ((t + phase) % block == 0) value = StandardNormal(rng);
    chain[t] = value;
  }
  const double ess = EffectiveSampleSize(chain);
  const double theory = static_cast<double>(n) / block;
  qInfo("sticky chain: ESS %.1f, theory %.1f", ess, theory);
  QVERIFY2(std::abs(ess / theory - 1.0) < 0.2,
           qPrintable(QString::asprintf("ESS %.1f, theory %.1f", ess, theory)));
}

void ChainSummaryTest::summarizeDrawsUsesRowsFromFirst() {
  // Rows before `first` are a wildly different burn-in; the summary must ignore them.
  const int rows = 400;
  const int first = 300;
  Eigen::MatrixXd draws(rows, 2);
  Rng rng(7);
  std::vector<double> tail0, tail1;
  for (int i = 0; i < rows; ++i) {
    const double a = i < first ? 1e6 : StandardNormal(rng);
    const double b = i < first ? -1e6 : 3.0 + 0.5 * StandardNormal(rng);
    draws(i, 0) = a;
    draws(i, 1) = b;
    if (i >= first) {
      tail0.push_back(a);
      tail1.push_back(b);
    }
  }
  const ChainSummary summary = SummarizeDraws(draws, first);
  QCOMPARE(summary.burn_in, first);
  QCOMPARE(static_cast<int>(summary.posterior_mean.size()), 2);
  const testing::SampleMoments m0 = testing::Moments(tail0);
  const testing::SampleMoments m1 = testing::Moments(tail1);
  // Same sums in possibly different order: agreement to rounding.
  QVERIFY(std::abs(summary.posterior_mean[0] - m0.mean) < 1e-12);
  QVERIFY(std::abs(summary.posterior_mean[1] - m1.mean) < 1e-12);
  QVERIFY(std::abs(summary.posterior_sd[0] - m0.sd) < 1e-12);
  QVERIFY(std::abs(summary.posterior_sd[1] - m1.sd) < 1e-12);
  QVERIFY(std::abs(summary.ess[0] - EffectiveSampleSize(tail0)) < 1e-9);
  QVERIFY(std::abs(summary.ess[1] - EffectiveSampleSize(tail1)) < 1e-9);

  // The sample sd has denominator count - 1: values 1, 2, 3, 4 give sqrt(5/3).
  Eigen::MatrixXd small(6, 1);
  small << 100.0, 100.0, 1.0, 2.0, 3.0, 4.0;
  const ChainSummary s = SummarizeDraws(small, 2);
  QVERIFY(std::abs(s.posterior_mean[0] - 2.5) < 1e-15);
  QVERIFY(std::abs(s.posterior_sd[0] - std::sqrt(5.0 / 3.0)) < 1e-15);
}

void ChainSummaryTest::briefReportMentionsTheFigures() {
  ChainSummary summary;
  summary.iterations = 5000;
  summary.acceptance_rate = 0.261;
  summary.ess = Eigen::Vector2d(41.2, 80.0);
  summary.seconds = 3.1;
  summary.burn_in = 3750;
  const QString report = QString::fromStdString(summary.BriefReport());
  QVERIFY2(report.contains("5000"), qPrintable(report));
  QVERIFY2(report.contains("26.1%"), qPrintable(report));
  QVERIFY2(report.contains("41.2"), qPrintable(report));
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::ChainSummaryTest)
#include "chain_summary_test.moc"
