// A chain's acceptance over time (issue 12, point 3): the windows' edges follow
// w = max(50, ceil(n / 20)); each window's counts leave the aborted iterations out; a window
// with no decision has no rate; the stuck windows are the zero windows after the first quarter.
// Checked against counts made by hand for a chain written here.

#include <QTest>

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "experiment/run/acceptance_history.h"
#include "samplers/metropolis_hastings.h"

namespace bps {

namespace {

// Iterations 0..n of chain 3, none accepted nor aborted.
std::vector<ChainSample> QuietChain(int iterations) {
  std::vector<ChainSample> samples(static_cast<std::size_t>(iterations) + 1);
  for (int i = 0; i <= iterations; ++i) {
    samples[i].iteration = i;
    samples[i].chain = 3;
    samples[i].theta = Eigen::VectorXd::Zero(1);
  }
  return samples;
}

}  // namespace

class AcceptanceHistoryTest : public QObject {
  Q_OBJECT
 private slots:
  void TheWindowSizeIsTheRule();
  void WindowsCountDecisionsByHand();
  void TheLastWindowTakesTheRest();
  void AChainWithoutIterationsHasNoWindows();
};

void AcceptanceHistoryTest::TheWindowSizeIsTheRule() {
  QCOMPARE(AcceptanceWindowSize(0), 0);
  QCOMPARE(AcceptanceWindowSize(1), 50);
  QCOMPARE(AcceptanceWindowSize(1000), 50);   // 20 windows of 50
  QCOMPARE(AcceptanceWindowSize(1001), 51);   // ceil(50.05): still at most 20 windows
  QCOMPARE(AcceptanceWindowSize(2000), 100);
  QCOMPARE(AcceptanceWindowSize(50000), 2500);
}

void AcceptanceHistoryTest::WindowsCountDecisionsByHand() {
  // 400 iterations: 8 windows of 50. The first quarter is iterations 1..100 (windows 0, 1).
  std::vector<ChainSample> samples = QuietChain(400);
  for (int i = 5; i <= 50; i += 5) samples[i].accepted = true;   // window 0: 10 accepted
  samples[7].aborted = samples[8].aborted = true;                // ... of 48 decided
  // Window 1 (51..100): nothing accepted, but in the first quarter: not stuck.
  for (int i = 101; i <= 110; ++i) samples[i].aborted = true;    // window 2: 40 decided,
  samples[120].accepted = true;                                  // 1 accepted
  for (int i = 151; i <= 200; ++i) samples[i].aborted = true;    // window 3: no decision
  samples[201].aborted = samples[230].aborted = samples[250].aborted = true;  // window 4: 0 of 47
  // Window 5 (251..300): 0 of 50.
  samples[333].accepted = true;                                  // window 6: 1 of 50
  // Window 7 (351..400): 0 of 50.
  // Iteration 0 is no decision even if marked (an aborted initial estimate).
  samples[0].aborted = true;

  const AcceptanceHistory history = AcceptanceOverTime(samples, 3);
  QCOMPARE(history.chain, 3);
  QCOMPARE(history.iterations, 400);
  QCOMPARE(history.window, 50);
  QCOMPARE(static_cast<int>(history.windows.size()), 8);
  const int decided[] = {48, 50, 40, 0, 47, 50, 50, 50};
  const int accepted[] = {10, 0, 1, 0, 0, 0, 1, 0};
  for (int w = 0; w < 8; ++w) {
    QCOMPARE(history.windows[w].first, 50 * w + 1);
    QCOMPARE(history.windows[w].last, 50 * w + 50);
    QCOMPARE(history.windows[w].decided, decided[w]);
    QCOMPARE(history.windows[w].accepted, accepted[w]);
  }
  QCOMPARE(history.windows[0].rate(), 10.0 / 48.0);
  QVERIFY(std::isnan(history.windows[3].rate()));
  QCOMPARE(history.stuck, (std::vector<int>{4, 5, 7}));

  const nlohmann::json json = AcceptanceHistoryJson(history);
  QCOMPARE(json.at("window_iterations").get<int>(), 50);
  QCOMPARE(json.at("windows").size(), std::size_t{8});
  QCOMPARE(json.at("windows")[2].at("first").get<int>(), 101);
  QCOMPARE(json.at("windows")[2].at("last").get<int>(), 150);
  QCOMPARE(json.at("windows")[2].at("decided").get<int>(), 40);
  QCOMPARE(json.at("windows")[2].at("accepted").get<int>(), 1);
  QCOMPARE(json.at("windows")[2].at("rate").get<double>(), 1.0 / 40.0);
  QVERIFY(json.at("windows")[3].at("rate").is_null());
  QCOMPARE(json.at("stuck_windows").get<std::vector<int>>(), (std::vector<int>{4, 5, 7}));

  QCOMPARE(AcceptanceHistoryLine(history),
           std::string("acceptance over time, chain 3 (8 windows of 50 iterations): 21% 0.0% "
                       "2.5% - 0.0% 0.0% 2.0% 0.0%\n"));
  const std::string warning = StuckChainWarning(history);
  QVERIFY2(warning.find("chain 3 accepted no proposal in iterations 201-250 and in 2 more "
                        "windows after the first quarter: a stuck chain") == 0,
           warning.c_str());

  // Accepting once in each late window clears the warning; the early zero window never counts.
  samples[240].accepted = samples[260].accepted = samples[390].accepted = true;
  const AcceptanceHistory moving = AcceptanceOverTime(samples, 3);
  QVERIFY(moving.stuck.empty());
  QCOMPARE(StuckChainWarning(moving), std::string());
}

void AcceptanceHistoryTest::TheLastWindowTakesTheRest() {
  // 1234 iterations: w = ceil(61.7) = 62, 19 full windows and a last one of 56.
  std::vector<ChainSample> samples = QuietChain(1234);
  for (int i = 1; i <= 1234; ++i) samples[i].accepted = true;
  const AcceptanceHistory history = AcceptanceOverTime(samples, 0);
  QCOMPARE(history.window, 62);
  QCOMPARE(static_cast<int>(history.windows.size()), 20);
  QCOMPARE(history.windows.back().first, 1179);
  QCOMPARE(history.windows.back().last, 1234);
  QCOMPARE(history.windows.back().decided, 56);
  QCOMPARE(history.windows.back().rate(), 1.0);
  QVERIFY(history.stuck.empty());
  // A chain that never moves after its first 300 iterations: stuck from the first window
  // whose first iteration - 1 is at least 1234 / 4 = 308.5: window 5, 311..372 (window 4
  // starts at 249).
  for (int i = 301; i <= 1234; ++i) samples[i].accepted = false;
  const AcceptanceHistory stuck = AcceptanceOverTime(samples, 0);
  QCOMPARE(stuck.stuck.front(), 5);
  QCOMPARE(static_cast<int>(stuck.stuck.size()), 15);
  QCOMPARE(stuck.windows[4].accepted, 300 - 248);  // 249..300 accepted, 301..310 not
  QVERIFY(StuckChainWarning(stuck).find("iterations 311-372 and in 14 more windows") !=
          std::string::npos);
}

void AcceptanceHistoryTest::AChainWithoutIterationsHasNoWindows() {
  const AcceptanceHistory history = AcceptanceOverTime(QuietChain(0), 1);
  QCOMPARE(history.iterations, 0);
  QCOMPARE(history.window, 0);
  QVERIFY(history.windows.empty());
  QVERIFY(history.stuck.empty());
  QCOMPARE(AcceptanceHistoryJson(history).at("windows").size(), std::size_t{0});
  QCOMPARE(AcceptanceOverTime({}, 1).iterations, 0);
}

}  // namespace bps

QTEST_APPLESS_MAIN(bps::AcceptanceHistoryTest)
#include "acceptance_history_test.moc"
