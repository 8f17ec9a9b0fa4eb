// The Hardware dock against a scripted link (offscreen): the e-stop key stops the device
// whichever widget has focus, in another window and with a modal dialog open, once per press;
// the button acts on the press; clearing the fault asks first and a "no" sends nothing; the
// dock shows the link's state, health and the latched e-stop; telemetry reaches the live
// plots with the tracking error against the reference; a bad address is refused with a
// message and nothing is sent; the link's handlers run on another thread.
#include <thread>

#include <QApplication>
#include <QLineEdit>
#include <QMainWindow>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTranslator>
#include <QVBoxLayout>
#include <QtTest>

#include "fake_hardware_link.h"
#include "hardware/estop_button.h"
#include "hardware/estop_key_filter.h"
#include "hardware/strip_chart.h"
#include "hardware/telemetry_panel.h"
#include "hardware/xy_path_view.h"
#include "hardware_dock.h"
#include "language.h"
#include "plants/pantograph/circle_reference.h"

using bps::widgets::EStopButton;
using bps::workbench::HardwareDock;
using bps::workbench::testing::FakeHardwareLink;

namespace {

bps::link::LinkHealth Connected(bps::link::DeviceState state, std::uint16_t flags = 0) {
  bps::link::LinkHealth health;
  health.link = bps::link::LinkState::kConnected;
  health.address = "udp://127.0.0.1:47000";
  health.device_name = "bps-pantograph-emulator";
  health.device_state = state;
  health.flags = flags;
  health.frames_per_second_in = 100.0;
  health.frames_per_second_out = 50.0;
  health.loss_percent = 2.5;
  health.crc_errors = 3;
  health.other_drops = 4;
  health.rtt_ms = 1.5;
  health.rtt_ms_max = 7.5;
  return health;
}

// As the link does: from another thread.
void PushFromIoThread(FakeHardwareLink& link, const bps::link::LinkHealth& health) {
  std::thread io([&] { link.PushHealth(health); });
  io.join();
}

// A window with the dock and widgets that take keys (a text field, a spin box, a text area).
struct Harness {
  FakeHardwareLink link;
  QMainWindow window;
  HardwareDock* dock = nullptr;
  QLineEdit* line = nullptr;
  QSpinBox* spin = nullptr;
  QPlainTextEdit* text = nullptr;

  Harness() {
    auto* central = new QWidget(&window);
    auto* layout = new QVBoxLayout(central);
    line = new QLineEdit(central);
    spin = new QSpinBox(central);
    text = new QPlainTextEdit(central);
    dock = new HardwareDock(link, central);
    layout->addWidget(line);
    layout->addWidget(spin);
    layout->addWidget(text);
    layout->addWidget(dock);
    window.setCentralWidget(central);
    window.resize(700, 1100);
    window.show();
    QApplication::setActiveWindow(&window);
  }
};

}  // namespace

class HardwareDockTest : public QObject {
  Q_OBJECT

 private slots:
  void KeyStopsWhicheverWidgetHasFocus() {
    Harness h;
    // Nothing connected: nothing to stop, nothing queued for the next device.
    QTest::keyClick(h.line, Qt::Key_F1);
    QCOMPARE(h.link.estops.load(), 0);
    PushFromIoThread(h.link, Connected(bps::link::DeviceState::kRunning));
    h.dock->Poll();
    const QKeySequence key = bps::widgets::EStopKeyFilter::DefaultKey();
    QCOMPARE(h.dock->estop_keys()->key(), key);
    int expected = 0;
    for (QWidget* target : std::initializer_list<QWidget*>{h.line, h.spin, h.text,
                                                          h.dock->clear_fault_button()}) {
      target->setFocus();
      QTest::keyClick(target, Qt::Key_F1);
      ++expected;
      QCOMPARE(h.link.estops.load(), expected);
    }
    // With Shift held it is still a stop.
    QTest::keyClick(h.line, Qt::Key_F1, Qt::ShiftModifier);
    QCOMPARE(h.link.estops.load(), ++expected);
    // The key never reaches the text field.
    QVERIFY(h.line->text().isEmpty());
    // Another key is not a stop (the control: the test can fail).
    QTest::keyClick(h.line, Qt::Key_F2);
    QTest::keyClick(h.line, Qt::Key_A);
    QCOMPARE(h.link.estops.load(), expected);
    QCOMPARE(h.line->text(), QStringLiteral("a"));
    // A held key's auto-repeats are not more stops.
    QKeyEvent repeat(QEvent::KeyPress, Qt::Key_F1, Qt::NoModifier, QString(), /*autorep=*/true);
    QApplication::sendEvent(h.text, &repeat);
    QCOMPARE(h.link.estops.load(), expected);
    // The press shows at once that the stop is on its way.
    QCOMPARE(h.dock->estop_button()->state(), EStopButton::State::kRequested);
  }

  void KeyStopsInAnotherWindowAndUnderAModalDialog() {
    Harness h;
    PushFromIoThread(h.link, Connected(bps::link::DeviceState::kReady));
    h.dock->Poll();
    QWidget other;  // another top-level window of the application (e.g. Compare)
    auto* field = new QLineEdit(&other);
    other.show();
    field->setFocus();
    QTest::keyClick(field, Qt::Key_F1);
    QCOMPARE(h.link.estops.load(), 1);
    // A modal dialog open (the clear-fault question): the key still stops.
    int stops_in_dialog = -1;
    QTimer::singleShot(0, [&] {
      QWidget* modal = QApplication::activeModalWidget();
      QVERIFY(modal != nullptr);
      QTest::keyClick(modal, Qt::Key_F1);
      stops_in_dialog = h.link.estops.load();
      modal->close();
    });
    QMessageBox::information(&h.window, QStringLiteral("modal"), QStringLiteral("modal"));
    QCOMPARE(stops_in_dialog, 2);
  }

  void ButtonActsOnThePress() {
    Harness h;
    EStopButton* button = h.dock->estop_button();
    QVERIFY(!button->isEnabled());  // nothing connected, nothing to stop
    QCOMPARE(button->state(), EStopButton::State::kDisconnected);
    PushFromIoThread(h.link, Connected(bps::link::DeviceState::kRunning));
    h.dock->Poll();
    QVERIFY(button->isEnabled());
    QCOMPARE(button->state(), EStopButton::State::kArmed);
    QVERIFY(button->text().contains(QStringLiteral("F1")));
    QTest::mousePress(button, Qt::LeftButton);
    QCOMPARE(h.link.estops.load(), 1);  // before the release
    QTest::mouseRelease(button, Qt::LeftButton);
    QCOMPARE(h.link.estops.load(), 1);
  }

  void LatchedStateIsShownAndClearingAsksFirst() {
    Harness h;
    bps::link::LinkHealth health = Connected(bps::link::DeviceState::kReady);
    health.estop_pending = true;
    PushFromIoThread(h.link, health);
    h.dock->Poll();
    QCOMPARE(h.dock->estop_button()->state(), EStopButton::State::kRequested);
    QVERIFY(!h.dock->clear_fault_button()->isEnabled());
    // The device acknowledges: e-stopped, torques zero.
    const auto now = std::chrono::steady_clock::now();
    h.link.AcknowledgeEStop(now - std::chrono::milliseconds(4), now);
    health = Connected(bps::link::DeviceState::kEStopped, bps::link::kFlagTorqueZero);
    health.fault = bps::link::FaultCause::kEmergencyStop;
    PushFromIoThread(h.link, health);
    h.dock->Poll();
    QCOMPARE(h.dock->estop_button()->state(), EStopButton::State::kLatched);
    QVERIFY(h.dock->estop_button()->isEnabled());  // pressing again is harmless
    QVERIFY(h.dock->estop_button()->text().contains(QStringLiteral("latched")));
    QVERIFY(h.dock->health_text(QStringLiteral("device")).contains(QStringLiteral("E-STOPPED")));
    QVERIFY(h.dock->health_text(QStringLiteral("note")).contains(QStringLiteral("4.0 ms")));
    QCOMPARE(h.dock->bridge().estop_acks().size(), std::size_t{1});
    QVERIFY(h.dock->clear_fault_button()->isEnabled());

    // "No" sends nothing.
    QString asked;
    h.dock->SetConfirm([&](QWidget*, const QString&, const QString& text) {
      asked = text;
      return false;
    });
    QTest::mouseClick(h.dock->clear_fault_button(), Qt::LeftButton);
    QVERIFY(asked.contains(QStringLiteral("Enable")));
    QCOMPARE(h.link.clear_faults.load(), 0);
    // "Yes" clears.
    h.dock->SetConfirm([](QWidget*, const QString&, const QString&) { return true; });
    QTest::mouseClick(h.dock->clear_fault_button(), Qt::LeftButton);
    QCOMPARE(h.link.clear_faults.load(), 1);
  }

  void TheRealQuestionDefaultsToNo() {
    Harness h;
    PushFromIoThread(h.link, Connected(bps::link::DeviceState::kFaulted));
    h.dock->Poll();
    QString title;
    QTimer::singleShot(0, [&] {
      auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
      QVERIFY(box != nullptr);
      title = box->windowTitle();
      QCOMPARE(box->defaultButton(), box->button(QMessageBox::No));
      QTest::keyClick(box, Qt::Key_Return);  // the default: No
    });
    QVERIFY(!h.dock->ClearFaultConfirmed());
    QCOMPARE(title, QStringLiteral("Clear fault"));
    QCOMPARE(h.link.clear_faults.load(), 0);
  }

  void DockShowsTheLinkState() {
    Harness h;
    QVERIFY(h.dock->health_text(QStringLiteral("link")).contains(QStringLiteral("not connected")));
    PushFromIoThread(h.link, Connected(bps::link::DeviceState::kReady, bps::link::kFlagHomed));
    h.dock->Poll();
    QVERIFY(h.dock->health_text(QStringLiteral("link")).contains(QStringLiteral("connected")));
    QVERIFY(h.dock->health_text(QStringLiteral("link")).contains(QStringLiteral("udp://127.0.0.1:47000")));
    QCOMPARE(h.dock->health_text(QStringLiteral("device")),
             QStringLiteral("bps-pantograph-emulator: ready (holding), homed"));
    QCOMPARE(h.dock->health_text(QStringLiteral("rates")), QStringLiteral("100 / 50"));
    QCOMPARE(h.dock->health_text(QStringLiteral("loss")), QStringLiteral("2.5 %"));
    QCOMPARE(h.dock->health_text(QStringLiteral("crc")), QStringLiteral("3 / 4"));
    QCOMPARE(h.dock->health_text(QStringLiteral("rtt")), QStringLiteral("1.5 ms (max 7.5 ms)"));
    bps::link::LinkHealth lost = Connected(bps::link::DeviceState::kReady);
    lost.link = bps::link::LinkState::kLost;
    lost.last_error = "link lost: no frame for 300 ms";
    PushFromIoThread(h.link, lost);
    h.dock->Poll();
    QVERIFY(h.dock->health_text(QStringLiteral("link")).contains(QStringLiteral("LOST")));
    QCOMPARE(h.dock->health_text(QStringLiteral("problem")),
             QStringLiteral("link lost: no frame for 300 ms"));
    // While the link is lost the e-stop stays armed (the client sends it when the link is back).
    QVERIFY(h.dock->estop_button()->isEnabled());
    // A command's answer is shown.
    PushFromIoThread(h.link, Connected(bps::link::DeviceState::kReady));
    h.dock->Poll();
    bps::link::CommandResult refused;
    refused.acknowledged = true;
    refused.result = bps::link::AckResult::kWrongState;
    refused.state = bps::link::DeviceState::kIdle;
    for (QPushButton* button : h.dock->findChildren<QPushButton*>()) {
      if (button->text() == QStringLiteral("Home")) QTest::mouseClick(button, Qt::LeftButton);
    }
    QCOMPARE(h.link.homes.load(), 1);
    std::thread io([&] { h.link.AnswerHome(refused); });
    io.join();
    h.dock->Poll();
    QVERIFY2(h.dock->health_text(QStringLiteral("note")).contains(QStringLiteral("Home refused")),
             qPrintable(h.dock->health_text(QStringLiteral("note"))));
  }

  void ConnectParsesTheAddress() {
    Harness h;
    h.dock->SetAddressText(QStringLiteral("udp://127.0.0.1:99999"));
    QVERIFY(!h.dock->ConnectLink());
    QCOMPARE(h.link.connects.load(), 0);
    QVERIFY(h.dock->health_text(QStringLiteral("note")).contains(QStringLiteral("99999")));
    h.dock->SetAddressText(QStringLiteral("udp://127.0.0.1:47001"));
    QCOMPARE(h.dock->address_text(), QStringLiteral("udp://127.0.0.1:47001"));
    QVERIFY(h.dock->ConnectLink());
    QCOMPARE(h.link.connects.load(), 1);
    QCOMPARE(h.link.last_address.port, 47001);
    h.dock->SetAddressText(QStringLiteral("serial:/dev/pts/7?baud=115200"));
    QCOMPARE(h.dock->address_text(), QStringLiteral("serial:/dev/pts/7?baud=115200"));
    QVERIFY(h.dock->ConnectLink());
    QCOMPARE(h.link.last_address.device, std::string("/dev/pts/7"));
    QCOMPARE(h.link.last_address.baud, 115200);
  }

  void TelemetryReachesThePlots() {
    Harness h;
    PushFromIoThread(h.link, Connected(bps::link::DeviceState::kRunning));
    const bps::CircleReference circle;  // the thesis' circle, the dock's default reference
    // 100 ticks in 10 frames, each sample 1 mm to the right of the reference.
    std::thread io([&] {
      for (int f = 0; f < 10; ++f) {
        bps::link::Telemetry frame;
        frame.episode_id = 7;
        frame.first_tick = 1 + 10 * f;
        frame.count = 10;
        frame.state = bps::link::DeviceState::kRunning;
        for (int i = 0; i < 10; ++i) {
          const double t = (frame.first_tick + i - 1) / 1000.0;
          const Eigen::Vector2d p = circle.Evaluate(t).position;
          frame.samples[i].x = static_cast<float>(p.x() + 1e-3);
          frame.samples[i].y = static_cast<float>(p.y());
          frame.samples[i].tau1 = 0.25f;
          frame.samples[i].tau2 = -0.5f;
        }
        h.link.PushTelemetry(frame);
      }
    });
    io.join();
    h.dock->Poll();
    bps::widgets::TelemetryPanel* panel = h.dock->telemetry();
    QCOMPARE(panel->episode_id(), 7u);
    QCOMPARE(panel->latest_tick(), 100u);
    // Every 5th tick is shown: ticks 1, 6, ..., 96.
    QCOMPARE(panel->path_view()->actual_count(), 20);
    QCOMPARE(panel->error_chart()->point_count(), 20);
    // 1 mm off; float32 positions near 0.2 m carry ~1e-8 m: 1e-4 mm is far above that.
    QVERIFY(std::abs(panel->latest_error_mm() - 1.0) < 1e-4);
    QCOMPARE(panel->torque_chart()->latest(0), 0.25);
    QCOMPARE(panel->torque_chart()->latest(1), -0.5);
    // A frame again (a resend) adds nothing; a new episode starts the plots again.
    bps::link::Telemetry again;
    again.episode_id = 7;
    again.first_tick = 91;
    again.count = 10;
    h.link.PushTelemetry(again);
    h.dock->Poll();
    QCOMPARE(panel->path_view()->actual_count(), 20);
    bps::link::Telemetry next = again;
    next.episode_id = 8;
    next.first_tick = 1;
    next.count = 1;
    h.link.PushTelemetry(next);
    h.dock->Poll();
    QCOMPARE(panel->episode_id(), 8u);
    QCOMPARE(panel->path_view()->actual_count(), 1);
  }

  void TurkishIsShown() {
    QVERIFY(bps::workbench::InstallTranslations(*QCoreApplication::instance(), "tr"));
    {
      Harness h;
      PushFromIoThread(h.link, Connected(bps::link::DeviceState::kReady, bps::link::kFlagHomed));
      h.dock->Poll();
      QVERIFY2(h.dock->estop_button()->text().startsWith(QStringLiteral("ACİL DURDURMA")),
               qPrintable(h.dock->estop_button()->text()));
      QCOMPARE(h.dock->health_text(QStringLiteral("device")),
               QStringLiteral("bps-pantograph-emulator: hazır (konumu tutuyor), başlangıçta"));
      QCOMPARE(h.dock->health_text(QStringLiteral("loss")), QStringLiteral("%2.5"));
    }
    for (QTranslator* translator : QCoreApplication::instance()->findChildren<QTranslator*>()) {
      QCoreApplication::removeTranslator(translator);
      delete translator;
    }
  }

  void HandlersAreRemovedWithTheDock() {
    FakeHardwareLink link;
    {
      HardwareDock dock(link);
      QCOMPARE(link.handler_count(), std::size_t{3});
    }
    QCOMPARE(link.handler_count(), std::size_t{0});
    // An e-stop ack after the dock is gone goes nowhere (no crash).
    const auto now = std::chrono::steady_clock::now();
    link.AcknowledgeEStop(now, now);
  }
};

QTEST_MAIN(HardwareDockTest)
#include "hardware_dock_test.moc"
