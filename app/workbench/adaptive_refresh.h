#pragma once
/// The live plots' refresh, paced by what the GUI thread can afford (issue 15, "Performance").
///
/// A refresh costs the GUI thread more than its own call: the decimation and replace() in the
/// call, then the chart repaints it causes, which Qt runs later (an update request a few ms
/// on). So AdaptiveRefresh measures what the thread really did: its CPU time
/// (CLOCK_THREAD_CPUTIME_ID) over each refresh cycle, keeps an estimate of that busy time per
/// cycle, and starts the next refresh busy / busy_budget after this one, so that the thread is
/// busy at most busy_budget of the time (0.3: an e-stop key press or a probe finds it busy at
/// most 30 % of the time). Everything the thread did in the cycle counts, the redraw and any
/// other work, so other load on the thread slows the refresh down too. (The event dispatcher's
/// awake/aboutToBlock signals would give wall-clock busy time, but Qt's glib dispatcher does
/// not emit awake on every wake-up: measured here, it read 0.) The interval is never shorter
/// than min_interval_ms (the 30 ms the plots refreshed at before) nor longer than
/// max_interval_ms (so the plots stay live).

#include <functional>

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace bps::workbench {

class AdaptiveRefresh : public QObject {
  Q_OBJECT

 public:
  struct Options {
    int min_interval_ms = 30;
    int max_interval_ms = 1000;
    double busy_budget = 0.3;  ///< the share of the GUI thread's time it may be busy, (0, 1]
  };

  /// The interval (ms) between refresh starts for cycles that keep the thread busy `busy_ms`:
  /// busy_ms / busy_budget, rounded up and clamped to [min_interval_ms, max_interval_ms].
  static int IntervalFor(double busy_ms, const Options& options);

  explicit AdaptiveRefresh(std::function<void()> refresh, QObject* parent = nullptr);
  AdaptiveRefresh(std::function<void()> refresh, Options options, QObject* parent = nullptr);

  void Start();
  void Stop();

  /// The interval chosen for the next refresh (ms).
  int interval_ms() const { return interval_ms_; }
  /// The estimate of the thread's busy time per refresh cycle (ms): rises at once to a busier
  /// cycle, decays towards quieter ones (one slow redraw is believed, one quick one is not).
  double busy_estimate_ms() const { return busy_estimate_ms_; }
  /// Cycles measured so far (a cycle ends when the next refresh starts), the sum and the
  /// largest of their busy times (ms), and the sum of their lengths (ms).
  long long measured() const { return measured_; }
  double busy_total_ms() const { return busy_total_ms_; }
  double busy_max_ms() const { return busy_max_ms_; }
  double cycle_total_ms() const { return cycle_total_ms_; }

 private:
  void OnTimer();

  std::function<void()> refresh_;
  Options options_;
  QTimer timer_;
  QElapsedTimer clock_;
  int interval_ms_ = 0;          // options_.min_interval_ms until measured
  qint64 cycle_start_ns_ = -1;   // -1: no cycle begun
  qint64 busy_at_cycle_start_ns_ = 0;
  double busy_estimate_ms_ = 0.0;
  long long measured_ = 0;
  double busy_total_ms_ = 0.0;
  double busy_max_ms_ = 0.0;
  double cycle_total_ms_ = 0.0;
};

}  // namespace bps::workbench
