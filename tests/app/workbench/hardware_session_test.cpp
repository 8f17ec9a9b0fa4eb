// The workbench against the real emulator over UDP on loopback (offscreen): the Hardware dock
// connects and shows the device; a chapter 6 tuning session runs from the GUI with its episodes
// on the device and a checkpoint after every iteration, its samples in the same plots' buffer;
// the e-stop key, pressed in a text field mid-session, latches the device (acknowledged zero
// torque) and pauses the session for the operator; clearing and resuming continues the chain.
//
// The emulator is the one built beside the workbench (build it first:
// cmake --build build/ci --target bps-pantograph-emulator); the test fails, naming the path, if
// it is not there.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLineEdit>
#include <QProcess>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

#include "experiment/presets/presets.h"
#include "hardware/estop_button.h"
#include "hardware/telemetry_panel.h"
#include "hardware_dock.h"
#include "hardware_link.h"
#include "main_window.h"

using bps::workbench::MainWindow;
using bps::workbench::RunController;

namespace {

constexpr int kTimeoutMs = 120000;  // generous: 5 s episodes on a shared, loaded machine

QString EmulatorPath() {
  return QFileInfo(QStringLiteral(BPS_WORKBENCH_PATH)).dir().absoluteFilePath(
      QStringLiteral("../emulator/bps-pantograph-emulator"));
}

}  // namespace

class HardwareSessionTest : public QObject {
  Q_OBJECT

 private slots:
  void SessionRunsAndTheKeyStopsIt() {
    const QString emulator_path = EmulatorPath();
    QVERIFY2(QFileInfo(emulator_path).isExecutable(),
             qPrintable(QStringLiteral("no emulator at %1: build bps-pantograph-emulator")
                            .arg(emulator_path)));
    QProcess emulator;
    emulator.start(emulator_path, {QStringLiteral("--udp"), QStringLiteral("127.0.0.1:0"),
                                   QStringLiteral("--quiet")});
    QVERIFY(emulator.waitForStarted(10000));
    QVERIFY(emulator.waitForReadyRead(10000));
    const QString line = QString::fromUtf8(emulator.readLine()).trimmed();
    QVERIFY2(line.startsWith(QStringLiteral("udp: ")), qPrintable(line));

    QTemporaryDir directory;
    {
      MainWindow window;
      auto* field = new QLineEdit(&window);  // a widget that takes keys, with focus
      window.statusBar()->addWidget(field);
      window.show();
      QVERIFY(window.LoadPreset(QStringLiteral("pantograph-ch6-pmmh")));
      window.SetIterations(40);
      bps::workbench::HardwareDock* dock = window.hardware();
      dock->SetAddressText(QStringLiteral("udp://") + line.mid(5));
      QVERIFY(dock->ConnectLink());
      QTRY_VERIFY_WITH_TIMEOUT(dock->connected(), 20000);
      QTRY_VERIFY_WITH_TIMEOUT(dock->health_text(QStringLiteral("device"))
                                   .contains(QStringLiteral("bps-pantograph-emulator")),
                               5000);
      QVERIFY(dock->estop_button()->isEnabled());

      QString error;
      QVERIFY2(window.StartHardwareSession(directory.path(), false, &error), qPrintable(error));
      QCOMPARE(window.controller().state(), RunController::State::kRunning);
      // Iteration 0 and 1 come from device episodes and are checkpointed.
      QTRY_VERIFY_WITH_TIMEOUT(window.controller().buffer().size() >= 2, kTimeoutMs);
      QVERIFY(QFile::exists(directory.filePath(QStringLiteral("checkpoint.json"))));
      // Mid-episode: the key in the text field.
      QTRY_VERIFY_WITH_TIMEOUT(dock->telemetry()->latest_tick() > 500, kTimeoutMs);
      field->setFocus();
      QTest::keyClick(field, Qt::Key_F1);
      QVERIFY(field->text().isEmpty());
      QTRY_COMPARE_WITH_TIMEOUT(dock->estop_button()->state(),
                                bps::widgets::EStopButton::State::kLatched, 5000);
      QCOMPARE(dock->bridge().estop_acks().size(), std::size_t{1});
      // The session stops for the operator instead of running through aborted episodes.
      QTRY_COMPARE_WITH_TIMEOUT(window.controller().state(), RunController::State::kPaused,
                                10000);
      window.controller().Stop();
      QTRY_VERIFY_WITH_TIMEOUT(window.controller().state() == RunController::State::kStopped,
                               kTimeoutMs);
      const int rows = window.controller().buffer().size();
      QVERIFY(rows >= 2);

      // Clear (confirmed) and resume from the checkpoint: the chain continues.
      dock->SetConfirm([](QWidget*, const QString&, const QString&) { return true; });
      // A clear sent while the link re-handshakes (the host descheduled past the device's
      // watchdog on a loaded machine: seen once in a full parallel test run) is lost like a
      // click during a reconnect; the operator clicks again, so the test does, at most 3 times.
      // The latch is released when the device reports idle, or ready when the host's link
      // re-enabled it after such a re-handshake (seen under load): both are cleared states.
      bool cleared = false;
      for (int attempt = 0; attempt < 3 && !cleared; ++attempt) {
        QVERIFY(dock->ClearFaultConfirmed());
        for (int waited = 0; waited < 10000 && !cleared; waited += 50) {
          QTest::qWait(50);
          const QString device = dock->health_text(QStringLiteral("device"));
          cleared = device.contains(QStringLiteral("idle")) ||
                    device.contains(QStringLiteral("ready"));
        }
      }
      QVERIFY2(cleared, qPrintable(dock->health_text(QStringLiteral("device"))));
      QVERIFY2(window.StartHardwareSession(directory.path(), true, &error), qPrintable(error));
      QTRY_VERIFY_WITH_TIMEOUT(window.controller().buffer().size() > rows, kTimeoutMs);
      window.controller().Stop();
      QTRY_VERIFY_WITH_TIMEOUT(window.controller().state() == RunController::State::kStopped,
                               kTimeoutMs);
      // A new session into a folder that holds one is refused, with the reason.
      QVERIFY(!window.StartHardwareSession(directory.path(), false, &error));
      QVERIFY2(error.contains(QStringLiteral("already holds")), qPrintable(error));
      dock->DisconnectLink();
    }
    emulator.terminate();
    QVERIFY(emulator.waitForFinished(10000));
  }
};

QTEST_MAIN(HardwareSessionTest)
#include "hardware_session_test.moc"
