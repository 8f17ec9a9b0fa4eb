#include "estop_benchmark.h"

#include <algorithm>
#include <cstdio>

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QKeyEvent>
#include <QStandardPaths>
#include <QWidget>

#include "experiment/presets/presets.h"
#include "hardware/estop_key_filter.h"
#include "hardware_dock.h"
#include "main_window.h"

namespace bps::workbench {
namespace {

using bps::link::DeviceState;
using Clock = std::chrono::steady_clock;

constexpr int kTickMs = 10;
constexpr int kPhaseTimeoutMs = 20000;  // homing and reconnects on a loaded machine
constexpr int kCommandRetryMs = 1000;   // a command whose effect is not seen by then is sent again

std::int64_t Ns(Clock::time_point t) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
}

double Percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t index =
      std::min(values.size() - 1, static_cast<std::size_t>(fraction * (values.size() - 1) + 0.5));
  return values[index];
}

}  // namespace

EStopBenchmark::EStopBenchmark(MainWindow& window, Options options, QObject* parent)
    : QObject(parent), window_(window), options_(std::move(options)) {
  tick_.setInterval(kTickMs);
  connect(&tick_, &QTimer::timeout, this, &EStopBenchmark::Tick);
}

EStopBenchmark::~EStopBenchmark() {
  if (presser_.joinable()) presser_.join();
  if (emulator_.state() != QProcess::NotRunning) {
    emulator_.terminate();
    if (!emulator_.waitForFinished(3000)) emulator_.kill();
  }
}

QString EStopBenchmark::FindEmulator() const {
  if (!options_.emulator.isEmpty()) return options_.emulator;
  const QString name = QStringLiteral("bps-pantograph-emulator");
  const QDir here(QCoreApplication::applicationDirPath());
  for (const QString& candidate :
       {here.filePath(name), here.filePath(QStringLiteral("../emulator/") + name)}) {
    if (QFileInfo(candidate).isExecutable()) return candidate;
  }
  return QStandardPaths::findExecutable(name);
}

void EStopBenchmark::Begin() {
  total_ms_.reserve(static_cast<std::size_t>(options_.trials));
  phase_clock_.start();
  if (!options_.link.isEmpty()) {
    phase_ = Phase::kConnecting;
    window_.hardware()->SetAddressText(options_.link);
    if (!window_.hardware()->ConnectLink()) return Fail(QStringLiteral("bad --link"));
    tick_.start();
    return;
  }
  const QString emulator = FindEmulator();
  if (emulator.isEmpty()) {
    return Fail(QStringLiteral("bps-pantograph-emulator not found beside the workbench or on "
                               "PATH; give --emulator PATH or --link LINK"));
  }
  phase_ = Phase::kStarting;
  emulator_.setProgram(emulator);
  emulator_.setArguments({QStringLiteral("--udp"), QStringLiteral("127.0.0.1:0"),
                          QStringLiteral("--quiet")});
  emulator_.setProcessChannelMode(QProcess::ForwardedErrorChannel);
  emulator_.start();
  if (!emulator_.waitForStarted(5000)) {
    return Fail(QStringLiteral("could not start %1: %2").arg(emulator, emulator_.errorString()));
  }
  tick_.start();
}

void EStopBenchmark::Tick() {
  HardwareDock& dock = *window_.hardware();
  HardwareLink& link = dock.bridge().link();
  if (phase_ != Phase::kDone && phase_ != Phase::kWaitingAck &&
      phase_clock_.elapsed() > kPhaseTimeoutMs) {
    return Fail(QStringLiteral("timed out in phase %1 of trial %2 (device %3, link %4)")
                    .arg(static_cast<int>(phase_))
                    .arg(trial_ + 1)
                    .arg(QString::fromLatin1(bps::link::DeviceStateName(link.health().device_state)))
                    .arg(QString::fromLatin1(bps::link::LinkStateName(link.health().link))));
  }
  switch (phase_) {
    case Phase::kStarting: {
      if (!emulator_.canReadLine()) return;
      const QString line = QString::fromUtf8(emulator_.readLine()).trimmed();
      if (!line.startsWith(QLatin1String("udp: "))) return;
      dock.SetAddressText(QStringLiteral("udp://") + line.mid(5));
      if (!dock.ConnectLink()) return Fail(QStringLiteral("the emulator printed %1").arg(line));
      phase_ = Phase::kConnecting;
      phase_clock_.restart();
      return;
    }
    case Phase::kConnecting:
      if (link.health().link != bps::link::LinkState::kConnected) return;
      // The plots: the default run at full speed, far longer than the benchmark.
      window_.LoadPreset(QString::fromStdString(bps::DefaultPresetName()));
      window_.SetIterations(10000000);
      if (!window_.StartRun()) return Fail(QStringLiteral("the plot run did not start"));
      cycles_at_start_ = window_.refresh_pacing().measured();
      busy_ms_at_start_ = window_.refresh_pacing().busy_total_ms();
      cycle_ms_at_start_ = window_.refresh_pacing().cycle_total_ms();
      phase_ = Phase::kPreparing;
      phase_clock_.restart();
      return;
    case Phase::kPreparing:
      Prepare();
      return;
    case Phase::kRunning:
      return;  // the presser thread is on its way
    case Phase::kWaitingAck: {
      const std::vector<EStopAck> acks = dock.bridge().estop_acks();
      if (acks.size() <= acks_before_) {
        if (phase_clock_.elapsed() > kPhaseTimeoutMs) {
          return Fail(QStringLiteral("no e-stop acknowledgement in trial %1").arg(trial_ + 1));
        }
        return;
      }
      if (presser_.joinable()) presser_.join();
      const EStopAck& ack = acks.back();
      const double posted = static_cast<double>(posted_ns_.load());
      total_ms_.push_back((Ns(ack.acknowledged) - posted) * 1e-6);
      gui_ms_.push_back((Ns(ack.requested) - posted) * 1e-6);
      link_ms_.push_back(ack.latency_ms());
      ++trial_;
      if (trial_ >= options_.trials) return Finish();
      phase_ = Phase::kPreparing;
      phase_clock_.restart();
      command_in_flight_ = false;
      last_seen_state_ = -1;
      return;
    }
    case Phase::kDone:
      return;
  }
}

// Brings the device from wherever it is to a running episode, one command at a time, from the
// health snapshot (never waiting on the link).
void EStopBenchmark::Prepare() {
  HardwareDock& dock = *window_.hardware();
  HardwareLink& link = dock.bridge().link();
  const bps::link::LinkHealth health = link.health();
  if (health.link != bps::link::LinkState::kConnected || health.estop_pending) return;
  // A command is sent once per state seen; again only if its effect has not shown in time.
  const int seen = static_cast<int>(health.device_state) * 2 +
                   ((health.flags & bps::link::kFlagHomed) != 0 ? 1 : 0);
  if (seen != last_seen_state_) {
    last_seen_state_ = seen;
    command_in_flight_ = false;
  }
  const bool may_send =
      !command_in_flight_ || phase_clock_.elapsed() - last_command_ms_ >= kCommandRetryMs;
  auto send = [&](auto&& command) {
    if (!may_send) return;
    command();
    command_in_flight_ = true;
    last_command_ms_ = phase_clock_.elapsed();
  };
  switch (health.device_state) {
    case DeviceState::kFaulted:
    case DeviceState::kEStopped:
      send([&] { link.ClearFault(dock.bridge().Recorder(QStringLiteral("Clear fault"))); });
      return;
    case DeviceState::kIdle:
      send([&] { link.Enable(dock.bridge().Recorder(QStringLiteral("Enable"))); });
      return;
    case DeviceState::kHoming:
      command_in_flight_ = false;
      return;
    case DeviceState::kReady:
      if ((health.flags & bps::link::kFlagHomed) == 0) {
        send([&] { link.Home(dock.bridge().Recorder(QStringLiteral("Home"))); });
        return;
      }
      send([&] {
        bps::link::SetGains gains;
        gains.kp_x = gains.kp_y = 200.0;
        gains.kd_x = gains.kd_y = 2.0;
        link.SetGains(gains, dock.bridge().Recorder(QStringLiteral("Set gains")));
        bps::link::StartEpisode start;
        start.episode_id = ++episode_id_;
        start.ticks = 5000;
        start.noise_seed = episode_id_;
        link.StartEpisode(start, dock.bridge().Recorder(QStringLiteral("Start episode")));
      });
      return;
    case DeviceState::kRunning:
      Press();
      return;
  }
}

void EStopBenchmark::Press() {
  // The focused widget (as a key press would find it), else the window.
  QWidget* target = QApplication::focusWidget();
  if (target == nullptr) target = &window_;
  acks_before_ = window_.hardware()->bridge().estop_acks().size();
  std::uniform_int_distribution<int> delay_ms(20, 400);
  const int delay = delay_ms(rng_);
  if (presser_.joinable()) presser_.join();
  phase_ = Phase::kWaitingAck;
  phase_clock_.restart();
  const int key = bps::widgets::EStopKeyFilter::DefaultKey()[0].key();
  // Made here: a QKeyEvent's constructor may create the application's keyboard device, a
  // QObject that must be born on the GUI thread.
  auto* press = new QKeyEvent(QEvent::KeyPress, key, Qt::NoModifier);
  auto* release = new QKeyEvent(QEvent::KeyRelease, key, Qt::NoModifier);
  presser_ = std::thread([this, target, delay, press, release] {
    std::this_thread::sleep_for(std::chrono::milliseconds(delay));
    posted_ns_.store(Ns(Clock::now()));
    // postEvent is thread-safe: the event waits in the GUI thread's queue like a real key.
    QCoreApplication::postEvent(target, press);
    QCoreApplication::postEvent(target, release);
  });
}

void EStopBenchmark::Finish() {
  tick_.stop();
  phase_ = Phase::kDone;
  const AdaptiveRefresh& pacing = window_.refresh_pacing();
  const double busy = pacing.busy_total_ms() - busy_ms_at_start_;
  const double cycles = pacing.cycle_total_ms() - cycle_ms_at_start_;
  const double refresh_hz =
      cycles > 0 ? (pacing.measured() - cycles_at_start_) / (cycles * 1e-3) : 0.0;
  const double p99 = Percentile(total_ms_, 0.99);
  std::printf("e-stop benchmark: %d presses of the e-stop key in the live window, plots running "
              "(%s at full speed), over %s\n",
              options_.trials, bps::DefaultPresetName().c_str(),
              qPrintable(QString::fromStdString(window_.hardware()->bridge().link().health().address)));
  std::printf("  key press -> acknowledged zero torque: p50 %.2f ms, p99 %.2f ms, max %.2f ms "
              "(target p99 < 50 ms) %s\n",
              Percentile(total_ms_, 0.5), p99,
              total_ms_.empty() ? 0.0 : *std::max_element(total_ms_.begin(), total_ms_.end()),
              p99 < 50.0 ? "PASS" : "MISS");
  std::printf("    of which the GUI thread (key queued -> EmergencyStop()): p50 %.2f ms, p99 %.2f "
              "ms; the link (EmergencyStop() -> ack): p50 %.2f ms, p99 %.2f ms\n",
              Percentile(gui_ms_, 0.5), Percentile(gui_ms_, 0.99), Percentile(link_ms_, 0.5),
              Percentile(link_ms_, 0.99));
  std::printf("  plots meanwhile: %.1f refreshes/s, GUI thread busy %.0f %% of the time "
              "(CPU time per refresh cycle)\n",
              refresh_hz, cycles > 0 ? 100.0 * busy / cycles : 0.0);
  std::fflush(stdout);
  if (options_.keep_open) return;
  window_.controller().Stop();
  QCoreApplication::exit(0);
}

void EStopBenchmark::Fail(const QString& message) {
  tick_.stop();
  phase_ = Phase::kDone;
  std::fprintf(stderr, "bps-workbench: e-stop benchmark: %s\n", qPrintable(message));
  window_.controller().Stop();
  QTimer::singleShot(0, [] { QCoreApplication::exit(1); });
}

}  // namespace bps::workbench
