// AdaptiveRefresh: the interval rule exactly, and the pacing on the thread: a refresh that
// costs 20 ms of CPU is slowed to at least 20 / 0.3 ms apart, a free one stays near 30 ms.
#include <ctime>

#include <QtTest>

#include "adaptive_refresh.h"

using bps::workbench::AdaptiveRefresh;

namespace {

double ThreadCpuMs() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return now.tv_sec * 1e3 + now.tv_nsec * 1e-6;
}

// Spins until this thread has used `ms` of CPU (not wall time: a loaded machine must not make
// the cost look smaller than it is).
void BurnCpu(double ms) {
  const double start = ThreadCpuMs();
  volatile double sink = 0.0;
  while (ThreadCpuMs() - start < ms) sink = sink + 1.0;
}

}  // namespace

class AdaptiveRefreshTest : public QObject {
  Q_OBJECT

 private slots:
  void IntervalIsBusyOverBudgetClamped() {
    const AdaptiveRefresh::Options options;  // 30 ms .. 1000 ms, budget 0.3
    QCOMPARE(AdaptiveRefresh::IntervalFor(0.0, options), 30);
    QCOMPARE(AdaptiveRefresh::IntervalFor(9.0, options), 30);    // 9 / 0.3 = 30
    QCOMPARE(AdaptiveRefresh::IntervalFor(15.0, options), 50);   // 15 / 0.3 = 50
    QCOMPARE(AdaptiveRefresh::IntervalFor(27.0, options), 90);   // the 27 ms redraw
    QCOMPARE(AdaptiveRefresh::IntervalFor(15.1, options), 51);   // rounded up, never under budget
    QCOMPARE(AdaptiveRefresh::IntervalFor(400.0, options), 1000);  // the plots stay live
    QCOMPARE(AdaptiveRefresh::IntervalFor(-5.0, options), 30);
    QCOMPARE(AdaptiveRefresh::IntervalFor(std::numeric_limits<double>::infinity(), options),
             1000);
    AdaptiveRefresh::Options half;
    half.busy_budget = 0.5;
    half.min_interval_ms = 10;
    QCOMPARE(AdaptiveRefresh::IntervalFor(20.0, half), 40);
  }

  void CostlyRefreshIsSlowedToTheBudget() {
    int refreshes = 0;
    AdaptiveRefresh pacing([&refreshes] {
      ++refreshes;
      BurnCpu(20.0);
    });
    pacing.Start();
    QTRY_VERIFY_WITH_TIMEOUT(pacing.measured() >= 6, 30000);  // generous: shared machine
    pacing.Stop();
    // Each cycle used >= 20 ms of CPU, so the estimate is >= 20 ms and the interval >= 20 / 0.3.
    QVERIFY2(pacing.busy_estimate_ms() >= 20.0, qPrintable(QString::number(pacing.busy_estimate_ms())));
    QVERIFY(pacing.interval_ms() >= 67);
    QVERIFY(pacing.busy_max_ms() >= 20.0);
    // The thread's CPU share over the cycles: each cycle lasts at least its interval from the
    // refresh's start, which from the second cycle on is >= busy / 0.3 of the previous one.
    // Generous bound (0.45 instead of 0.3): the first cycle ran at the 30 ms start interval, and
    // the test's own event handling is counted too.
    QVERIFY2(pacing.busy_total_ms() / pacing.cycle_total_ms() < 0.45,
             qPrintable(QString::number(pacing.busy_total_ms() / pacing.cycle_total_ms())));
  }

  void CheapRefreshStaysFast() {
    int refreshes = 0;
    AdaptiveRefresh pacing([&refreshes] { ++refreshes; });
    pacing.Start();
    QTRY_VERIFY_WITH_TIMEOUT(pacing.measured() >= 10, 30000);
    pacing.Stop();
    // A no-op cycle uses far under 1 ms of CPU; 100 ms would need 30 ms of CPU per cycle.
    QVERIFY2(pacing.interval_ms() <= 100, qPrintable(QString::number(pacing.interval_ms())));
    QCOMPARE(refreshes, static_cast<int>(pacing.measured()) + 1);  // the last one not yet measured
  }

  void StopStopsTheRefresh() {
    int refreshes = 0;
    AdaptiveRefresh pacing([&refreshes] { ++refreshes; });
    pacing.Start();
    QTRY_VERIFY_WITH_TIMEOUT(refreshes >= 2, 30000);
    pacing.Stop();
    const int stopped_at = refreshes;
    QTest::qWait(200);  // several intervals: none may come
    QCOMPARE(refreshes, stopped_at);
  }
};

QTEST_MAIN(AdaptiveRefreshTest)
#include "adaptive_refresh_test.moc"
