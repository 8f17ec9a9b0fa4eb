#pragma once
/// `bps-workbench --estop-benchmark [--trials N] [--link LINK | --emulator PATH]` (issue 15,
/// "Performance"): the emergency stop measured from the key press in the live window to the
/// device's acknowledged zero torque, while the plots are busy.
///
/// It starts the emulator over UDP on loopback (bps-pantograph-emulator --udp 127.0.0.1:0, found
/// beside the workbench or on PATH; or connects to --link), connects the Hardware dock, and
/// starts the default cart-pole run at full speed in the same window, so that the live plots
/// redraw as fast as the adaptive refresh lets them (a worse load on the GUI thread than a
/// hardware session's, whose iterations take 5 s). Then, N times: Enable, Home, a test episode;
/// while the episode runs, a thread of its own posts the e-stop key (F1) to the focused widget
/// at a random moment, as the window system would: the key may arrive while the GUI thread is in
/// the middle of a redraw, and waits for it as a real key press would. The latency is the
/// device's acknowledgement time (LinkClient::OnEmergencyStopAcknowledged) minus the post time;
/// it is split into the GUI's part (post to EmergencyStop()) and the link's (EmergencyStop() to
/// the ack). Prints p50, p99 and max (target p99 < 50 ms) and exits 0 (1 if it could not run).
/// --keep-open leaves the window and the latched device as they are after the last trial.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <random>
#include <thread>
#include <vector>

#include <QElapsedTimer>
#include <QObject>
#include <QProcess>
#include <QString>
#include <QTimer>

namespace bps::workbench {

class MainWindow;

class EStopBenchmark : public QObject {
  Q_OBJECT

 public:
  struct Options {
    int trials = 30;
    QString link;      ///< connect here; empty: start the emulator
    QString emulator;  ///< the emulator's path; empty: beside the workbench, then PATH
    bool keep_open = false;
  };

  EStopBenchmark(MainWindow& window, Options options, QObject* parent = nullptr);
  ~EStopBenchmark() override;
  void Begin();

 private:
  enum class Phase { kStarting, kConnecting, kPreparing, kRunning, kWaitingAck, kDone };
  void Tick();
  void Prepare();
  void Press();
  void Finish();
  void Fail(const QString& message);
  QString FindEmulator() const;

  MainWindow& window_;
  Options options_;
  QProcess emulator_;
  QTimer tick_;
  QElapsedTimer phase_clock_;
  Phase phase_ = Phase::kStarting;
  int trial_ = 0;
  std::uint32_t episode_id_ = 1000;
  std::size_t acks_before_ = 0;
  bool command_in_flight_ = false;
  qint64 last_command_ms_ = 0;
  int last_seen_state_ = -1;
  std::thread presser_;
  std::atomic<std::int64_t> posted_ns_{0};  // steady clock, ns since epoch
  std::mt19937_64 rng_{20261216};
  std::vector<double> total_ms_, gui_ms_, link_ms_;
  long long cycles_at_start_ = 0;
  double busy_ms_at_start_ = 0.0, cycle_ms_at_start_ = 0.0;
};

}  // namespace bps::workbench
