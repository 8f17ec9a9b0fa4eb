// The link client's sliding windows on made-up times: frames per second over exactly the last
// second, loss from sequence gaps over the last five, the round trip's latest and maximum.

#include <QTest>

#include "link/host/link_client_statistics.h"

namespace bps::link {
namespace {

using Clock = LinkClientStatistics::Clock;
using std::chrono::milliseconds;

const Clock::time_point kT0 = Clock::time_point() + std::chrono::hours(1);

}  // namespace

class LinkClientStatisticsTest : public QObject {
  Q_OBJECT

 private slots:
  void ratesCountTheLastSecond() {
    LinkClientStatistics stats;
    for (int i = 0; i < 100; ++i) stats.FrameIn(kT0 + milliseconds(10 * i), 0);  // 100/s
    for (int i = 0; i < 50; ++i) stats.FrameOut(kT0 + milliseconds(20 * i));     // 50/s
    QCOMPARE(stats.frames_per_second_in(kT0 + milliseconds(999)), 100.0);
    QCOMPARE(stats.frames_per_second_out(kT0 + milliseconds(999)), 50.0);
    // Half a second later, the first half of each stream has left the window.
    QCOMPARE(stats.frames_per_second_in(kT0 + milliseconds(1499)), 50.0);
    QCOMPARE(stats.frames_per_second_out(kT0 + milliseconds(1499)), 25.0);
    QCOMPARE(stats.frames_per_second_in(kT0 + milliseconds(5000)), 0.0);
  }

  void lossIsMissingOverReceivedPlusMissing() {
    LinkClientStatistics stats;
    QCOMPARE(stats.loss_percent(kT0), 0.0);  // nothing received: no loss to speak of
    // 90 frames received, 10 missing (a gap of 1 before every 9th): 10 %.
    for (int i = 0; i < 90; ++i) stats.FrameIn(kT0 + milliseconds(10 * i), i % 9 == 8 ? 1 : 0);
    QCOMPARE(stats.loss_percent(kT0 + milliseconds(900)), 10.0);
    // A burst of 100 lost before one frame, 4 s later: 110 missing of 201.
    stats.FrameIn(kT0 + milliseconds(4900), 100);
    QCOMPARE(stats.loss_percent(kT0 + milliseconds(4900)), 100.0 * 110 / 201);
    // 5 s after the first frames they are forgotten, and their gaps with them.
    QCOMPARE(stats.loss_percent(kT0 + milliseconds(5895)), 100.0 * 100 / 101);
  }

  void roundTripLatestAndWindowMaximum() {
    LinkClientStatistics stats;
    stats.RoundTrip(kT0, 30.0);
    stats.RoundTrip(kT0 + milliseconds(1000), 2.0);
    QCOMPARE(stats.rtt_ms(), 2.0);
    QCOMPARE(stats.rtt_ms_max(kT0 + milliseconds(1000)), 30.0);
    QCOMPARE(stats.rtt_ms_max(kT0 + milliseconds(5000)), 2.0);  // the 30 ms one is 5 s old
    QCOMPARE(stats.rtt_ms_max(kT0 + milliseconds(7000)), 0.0);
    QCOMPARE(stats.rtt_ms(), 2.0);  // the latest stays the latest
  }

  void clearForgetsEverything() {
    LinkClientStatistics stats;
    stats.FrameIn(kT0, 5);
    stats.FrameOut(kT0);
    stats.RoundTrip(kT0, 4.0);
    stats.Clear();
    QCOMPARE(stats.frames_per_second_in(kT0), 0.0);
    QCOMPARE(stats.frames_per_second_out(kT0), 0.0);
    QCOMPARE(stats.loss_percent(kT0), 0.0);
    QCOMPARE(stats.rtt_ms(), 0.0);
    QCOMPARE(stats.rtt_ms_max(kT0), 0.0);
  }
};

}  // namespace bps::link

QTEST_APPLESS_MAIN(bps::link::LinkClientStatisticsTest)
#include "link_client_statistics_test.moc"
