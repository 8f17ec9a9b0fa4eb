// The comparison's statistics (core/compare/compare_statistics.h) against values worked out by
// hand: mean and sample sd, the finite-only moments, the curve points' x in iterations and in
// rollouts, and the settled iteration of made-up curves.
#include <cmath>
#include <limits>
#include <vector>

#include <QtTest>

#include "compare/compare_statistics.h"

namespace bps {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
// Sums of four small doubles: a few ulps at most.
constexpr double kTolerance = 1e-12;

}  // namespace

class CompareStatisticsTest : public QObject {
  Q_OBJECT

 private slots:
  void MomentsMatchHandComputedValues() {
    // 1, 2, 3, 4: mean 2.5; squared deviations 2.25 + 0.25 + 0.25 + 2.25 = 5, sd sqrt(5 / 3).
    const MeanSd moments = Moments({1.0, 2.0, 3.0, 4.0});
    QCOMPARE(moments.mean, 2.5);
    QVERIFY(std::abs(moments.sd - std::sqrt(5.0 / 3.0)) < kTolerance);
    QCOMPARE(moments.count, 4);
    QCOMPARE(moments.excluded, 0);
    // One value: its mean, no sd; none: neither.
    const MeanSd one = Moments({7.0});
    QCOMPARE(one.mean, 7.0);
    QVERIFY(std::isnan(one.sd));
    const MeanSd none = Moments({});
    QVERIFY(std::isnan(none.mean) && std::isnan(none.sd));
    QCOMPARE(none.finite(), 0);
  }

  void FiniteMomentsLeaveOutDivergedValues() {
    // 1 and 3 remain: mean 2, sd sqrt(((1-2)^2 + (3-2)^2) / 1) = sqrt(2).
    const MeanSd moments = FiniteMoments({1.0, kNan, 3.0, kInf});
    QCOMPARE(moments.mean, 2.0);
    QVERIFY(std::abs(moments.sd - std::sqrt(2.0)) < kTolerance);
    QCOMPARE(moments.count, 4);
    QCOMPARE(moments.excluded, 2);
    QCOMPARE(moments.finite(), 2);
    // Plain Moments lets the NaN through.
    QVERIFY(std::isnan(Moments({1.0, kNan}).mean));
    const MeanSd all_diverged = FiniteMoments({kNan, -kInf});
    QCOMPARE(all_diverged.finite(), 0);
    QVERIFY(std::isnan(all_diverged.mean));
  }

  void CurvePointsCountIterationsAndRollouts() {
    // PMMH-like: iterations 0.., N = 10 particles; iteration 0 already ran one estimate.
    const std::vector<double> a = {0.0, 2.0, 4.0};
    const std::vector<double> b = {2.0, 4.0, 6.0, 8.0};  // longer: cut to the shortest
    const std::vector<CurvePoint> pmmh = CurveStatistics({&a, &b}, 0, 10);
    QCOMPARE(pmmh.size(), std::size_t{3});
    QCOMPARE(pmmh[0].iteration, 0LL);
    QCOMPARE(pmmh[0].rollouts, 10LL);
    QCOMPARE(pmmh[2].iteration, 2LL);
    QCOMPARE(pmmh[2].rollouts, 30LL);
    QCOMPARE(pmmh[1].mean, 3.0);
    QVERIFY(std::abs(pmmh[1].sd - std::sqrt(2.0)) < kTolerance);  // (2, 4): sd sqrt(2)
    // Gradient-like: iterations 1.., batches of 100; one run has no sd.
    const std::vector<CurvePoint> gradient = CurveStatistics({&a}, 1, 100);
    QCOMPARE(gradient.front().iteration, 1LL);
    QCOMPARE(gradient.front().rollouts, 100LL);
    QCOMPARE(gradient.back().rollouts, 300LL);
    QVERIFY(std::isnan(gradient.front().sd));
    QVERIFY(CurveStatistics({}, 0, 1).empty());
  }

  void SettledIterationOnMadeUpCurves() {
    // Rising: first 0, last quarter (2 of 8 values) mean 10, target 0 + 0.9 * 10 = 9, first
    // reached at index 3 -> iteration 3 + first_iteration.
    const std::vector<double> rising = {0.0, 5.0, 8.0, 9.0, 10.0, 10.0, 10.0, 10.0};
    QCOMPARE(SettledIteration(rising, 1), 4.0);
    QCOMPARE(SettledIteration(rising, 0), 3.0);
    // Falling (an error): first 100, tail mean 0, target 10, first <= 10 at index 2.
    const std::vector<double> falling = {100.0, 50.0, 10.0, 5.0, 0.0, 0.0, 0.0, 0.0};
    QCOMPARE(SettledIteration(falling, 1), 3.0);
    // Flat: the first value already covers 90% of no rise.
    QCOMPARE(SettledIteration({3.0, 3.0, 3.0, 3.0}, 0), 0.0);
    // Short curve: quarter = max(1, 3 / 4) = 1, tail = last value 10, target 9: index 2.
    QCOMPARE(SettledIteration({0.0, 1.0, 10.0}, 1), 3.0);
    QVERIFY(std::isnan(SettledIteration({}, 0)));
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::CompareStatisticsTest)
#include "compare_statistics_test.moc"
