#pragma once
/// `bps-workbench --benchmark` (issue 5, "Performance"): while the default cart-pole PMMH preset
/// runs at full speed for K iterations (50,000 by default) in the live window, measures
///   - the GUI event loop's latency: a 5 ms probe timer's lateness (p50, p99; target p99 < 50 ms),
///   - the plot refresh rate: refreshes that drew new rows per second (target >= 20 Hz),
///   - the GUI thread's busy time (adaptive_refresh.h): per refresh cycle, mean and largest,
///     its share of the time (target <= 30 %) and the refresh interval it led to,
///   - the run's iterations per second, against the same run headless on the same machine
///     (target >= 90 %),
/// prints them with the targets and exits 0 (1 if the run failed). Figures, not assertions: the
/// machines are shared and noisy (DEVELOPERS.md).

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <vector>

namespace bps::workbench {

class MainWindow;

class WorkbenchBenchmark : public QObject {
  Q_OBJECT

 public:
  WorkbenchBenchmark(MainWindow& window, int iterations, QObject* parent = nullptr);
  /// Loads the preset and starts the run and the probe.
  void Begin();

 private:
  void OnProbe();
  void OnFinished();

  MainWindow& window_;
  int iterations_;
  QTimer probe_;
  QElapsedTimer clock_;
  qint64 last_probe_ns_ = 0;
  std::vector<double> lateness_ms_;
  long long refreshes_at_start_ = 0;
  long long cycles_at_start_ = 0;
  double busy_ms_at_start_ = 0.0;
  double cycle_ms_at_start_ = 0.0;
};

}  // namespace bps::workbench
