#include "hardware_dock.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QStackedWidget>
#include <QVBoxLayout>

#include "hardware/estop_button.h"
#include "hardware/estop_key_filter.h"
#include "hardware/telemetry_panel.h"

namespace bps::workbench {
namespace {

using bps::link::DeviceState;
using bps::link::LinkState;

const int kBaudRates[] = {921600, 460800, 230400, 115200, 57600, 38400, 19200, 9600};

QString LinkStateText(LinkState state) {
  switch (state) {
    case LinkState::kDisconnected: return HardwareDock::tr("not connected");
    case LinkState::kConnecting: return HardwareDock::tr("connecting…");
    case LinkState::kConnected: return HardwareDock::tr("connected");
    case LinkState::kLost: return HardwareDock::tr("LOST: no frames, reconnecting");
    case LinkState::kRefused: return HardwareDock::tr("refused: another host holds the device");
  }
  return QString();
}

QString DeviceStateText(DeviceState state) {
  switch (state) {
    case DeviceState::kIdle: return HardwareDock::tr("idle (motors off)");
    case DeviceState::kHoming: return HardwareDock::tr("homing");
    case DeviceState::kReady: return HardwareDock::tr("ready (holding)");
    case DeviceState::kRunning: return HardwareDock::tr("running an episode");
    case DeviceState::kFaulted: return HardwareDock::tr("FAULTED (torques zero)");
    case DeviceState::kEStopped: return HardwareDock::tr("E-STOPPED (latched)");
  }
  return QString();
}

QString FaultText(bps::link::FaultCause cause) {
  switch (cause) {
    case bps::link::FaultCause::kNone: return QString();
    case bps::link::FaultCause::kWatchdog: return HardwareDock::tr("watchdog: the host was silent");
    case bps::link::FaultCause::kEmergencyStop: return HardwareDock::tr("emergency stop");
    case bps::link::FaultCause::kWorkspace: return HardwareDock::tr("left the workspace box");
    case bps::link::FaultCause::kSingularity: return HardwareDock::tr("near a singularity");
    case bps::link::FaultCause::kSensor: return HardwareDock::tr("sensor fault");
    case bps::link::FaultCause::kHostStop: return HardwareDock::tr("stopped by the host: the session's failure stop, or Stop");
    case bps::link::FaultCause::kDisabled: return HardwareDock::tr("disabled by the host");
  }
  return QString();
}

bool AskYesNo(QWidget* parent, const QString& title, const QString& text) {
  return QMessageBox::question(parent, title, text, QMessageBox::Yes | QMessageBox::No,
                               QMessageBox::No) == QMessageBox::Yes;
}

}  // namespace

HardwareDock::HardwareDock(HardwareLink& link, QWidget* parent)
    : QWidget(parent), link_(link), confirm_(AskYesNo) {
  bridge_ = std::make_unique<HardwareBridge>(link_);
  keys_ = std::make_unique<bps::widgets::EStopKeyFilter>([this] { EmergencyStop(); });

  estop_ = new bps::widgets::EStopButton(this);
  estop_->SetShortcutText(keys_->key());
  connect(estop_, &bps::widgets::EStopButton::emergencyStop, this, &HardwareDock::EmergencyStop);

  // The link.
  auto* link_box = new QGroupBox(tr("Link"), this);
  auto* link_form = new QFormLayout(link_box);
  BuildLinkGroup(link_box, link_form);

  // Health: the link and the device on full rows, the figures two to a row.
  auto* health_box = new QGroupBox(tr("Link health"), this);
  auto* health_grid = new QGridLayout(health_box);
  auto label = [health_box] {
    auto* l = new QLabel(health_box);
    l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    l->setWordWrap(true);
    return l;
  };
  link_label_ = label();
  device_label_ = label();
  rates_label_ = label();
  loss_label_ = label();
  crc_label_ = label();
  rtt_label_ = label();
  problem_label_ = label();
  auto name = [health_box](const QString& text) {
    auto* l = new QLabel(text, health_box);
    l->setWordWrap(true);  // longer in Turkish; the dock never scrolls sideways
    return l;
  };
  health_grid->addWidget(name(tr("Link:")), 0, 0);
  health_grid->addWidget(link_label_, 0, 1, 1, 3);
  health_grid->addWidget(name(tr("Device:")), 1, 0);
  health_grid->addWidget(device_label_, 1, 1, 1, 3);
  health_grid->addWidget(name(tr("Frames/s in / out:")), 2, 0);
  health_grid->addWidget(rates_label_, 2, 1);
  health_grid->addWidget(name(tr("Loss (last 5 s):")), 2, 2);
  health_grid->addWidget(loss_label_, 2, 3);
  health_grid->addWidget(name(tr("CRC errors / other drops:")), 3, 0);
  health_grid->addWidget(crc_label_, 3, 1);
  health_grid->addWidget(name(tr("Round trip:")), 3, 2);
  health_grid->addWidget(rtt_label_, 3, 3);
  health_grid->addWidget(name(tr("Last problem:")), 4, 0);
  health_grid->addWidget(problem_label_, 4, 1, 1, 3);
  health_grid->setColumnStretch(1, 1);
  health_grid->setColumnStretch(3, 1);

  // Device commands.
  auto* device_box = new QGroupBox(tr("Device"), this);
  auto* device_layout = new QVBoxLayout(device_box);
  auto* row = new QHBoxLayout;
  enable_ = new QPushButton(tr("Enable"), device_box);
  enable_->setToolTip(tr("Motors on, holding position (from idle)"));
  home_ = new QPushButton(tr("Home"), device_box);
  home_->setToolTip(tr("Move to the home point cw and hold; episodes start from there"));
  stop_ = new QPushButton(tr("Stop"), device_box);
  stop_->setToolTip(tr("End the running episode and hold position (not an emergency stop)"));
  disable_ = new QPushButton(tr("Disable"), device_box);
  disable_->setToolTip(tr("Motors off, back to idle"));
  clear_fault_ = new QPushButton(tr("Clear fault…"), device_box);
  clear_fault_->setToolTip(tr("Leave the faulted or e-stopped state for idle (asks first)"));
  // Two rows: what moves the robot, then what turns it off or recovers it.
  row->addWidget(enable_);
  row->addWidget(home_);
  row->addWidget(stop_);
  auto* row2 = new QHBoxLayout;
  row2->addWidget(disable_);
  row2->addWidget(clear_fault_);
  device_layout->addLayout(row);
  device_layout->addLayout(row2);
  auto* test_row = new QHBoxLayout;
  test_kp_ = new QDoubleSpinBox(device_box);
  test_kp_->setRange(0.0, 5000.0);
  test_kp_->setValue(200.0);
  test_kp_->setSuffix(tr(" N/m"));
  test_kd_ = new QDoubleSpinBox(device_box);
  test_kd_->setRange(0.0, 100.0);
  test_kd_->setDecimals(3);
  test_kd_->setValue(2.0);
  test_kd_->setSuffix(tr(" N s/m"));
  test_episode_ = new QPushButton(tr("Run test episode"), device_box);
  test_episode_->setToolTip(
      tr("One 5 s episode of plain PD with these gains on both axes, no exploration noise "
         "(needs Home first)"));
  test_row->addWidget(new QLabel(tr("kp"), device_box));
  test_row->addWidget(test_kp_);
  test_row->addWidget(new QLabel(tr("kd"), device_box));
  test_row->addWidget(test_kd_);
  test_row->addWidget(test_episode_, 1);
  device_layout->addLayout(test_row);
  note_label_ = new QLabel(device_box);
  note_label_->setWordWrap(true);
  device_layout->addWidget(note_label_);

  connect(enable_, &QPushButton::clicked, this,
          [this] { link_.Enable(bridge_->Recorder(tr("Enable"))); });
  connect(home_, &QPushButton::clicked, this,
          [this] { link_.Home(bridge_->Recorder(tr("Home"))); });
  connect(stop_, &QPushButton::clicked, this,
          [this] { link_.StopEpisode(running_episode_, bridge_->Recorder(tr("Stop"))); });
  connect(disable_, &QPushButton::clicked, this,
          [this] { link_.Disable(bridge_->Recorder(tr("Disable"))); });
  connect(clear_fault_, &QPushButton::clicked, this, [this] { ClearFaultConfirmed(); });
  connect(test_episode_, &QPushButton::clicked, this, &HardwareDock::RunTestEpisode);

  auto* session_box = new QGroupBox(tr("Tuning session (chapter 6)"), this);
  auto* session_layout = new QVBoxLayout(session_box);
  auto* session_row = new QHBoxLayout;
  tune_ = new QPushButton(tr("Tune on the device…"), session_box);
  tune_->setToolTip(tr("Run the experiment in the form (the pantograph, task-space PD, PMMH) "
                       "with its episodes on the device; checkpointed into a folder you choose "
                       "after every iteration"));
  resume_ = new QPushButton(tr("Resume session…"), session_box);
  resume_->setToolTip(tr("Continue a session from its folder's checkpoint, where it stopped"));
  session_row->addWidget(tune_);
  session_row->addWidget(resume_);
  session_layout->addLayout(session_row);
  session_label_ = new QLabel(tr("The plots in the middle show the session like a simulated "
                                 "run; Stop in the tool bar ends it."), session_box);
  session_label_->setWordWrap(true);
  session_layout->addWidget(session_label_);
  connect(tune_, &QPushButton::clicked, this, [this] { emit tuningRequested(false); });
  connect(resume_, &QPushButton::clicked, this, [this] { emit tuningRequested(true); });

  auto* telemetry_box = new QGroupBox(tr("Live telemetry"), this);
  auto* telemetry_layout = new QVBoxLayout(telemetry_box);
  telemetry_ = new bps::widgets::TelemetryPanel(telemetry_box);
  telemetry_layout->addWidget(telemetry_);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(estop_);
  layout->addWidget(link_box);
  layout->addWidget(health_box);
  layout->addWidget(device_box);
  layout->addWidget(session_box);
  layout->addWidget(telemetry_box, 1);

  poll_.setInterval(kIdlePollMs);
  connect(&poll_, &QTimer::timeout, this, &HardwareDock::Poll);
  poll_.start();
  ShowHealth(link_.health());
}

HardwareDock::~HardwareDock() = default;

void HardwareDock::BuildLinkGroup(QWidget* parent, QFormLayout* form) {
  kind_ = new QComboBox(parent);
  kind_->addItem(tr("UDP (network)"));
  kind_->addItem(tr("Serial port"));
  address_stack_ = new QStackedWidget(parent);
  udp_address_ = new QLineEdit(QStringLiteral("127.0.0.1:47000"), address_stack_);
  udp_address_->setPlaceholderText(tr("host:port of the device"));
  udp_address_->setToolTip(tr("The device's address, as in udp://HOST:PORT"));
  auto* serial_row = new QWidget(address_stack_);
  auto* serial_layout = new QHBoxLayout(serial_row);
  serial_layout->setContentsMargins(0, 0, 0, 0);
  serial_port_ = new QComboBox(serial_row);
  serial_port_->setEditable(true);
  serial_port_->setToolTip(tr("A serial device (a pseudo-terminal path such as /dev/pts/7 "
                              "works too)"));
  refresh_ports_ = new QPushButton(tr("Refresh"), serial_row);
  refresh_ports_->setToolTip(tr("List the serial ports again"));
  baud_ = new QComboBox(serial_row);
  for (int rate : kBaudRates) baud_->addItem(QString::number(rate), rate);
  baud_->setToolTip(tr("Baud rate (8N1, no flow control)"));
  serial_layout->addWidget(serial_port_, 1);
  serial_layout->addWidget(baud_);
  serial_layout->addWidget(refresh_ports_);
  address_stack_->addWidget(udp_address_);
  address_stack_->addWidget(serial_row);
  connect(kind_, &QComboBox::currentIndexChanged, address_stack_,
          &QStackedWidget::setCurrentIndex);
  connect(refresh_ports_, &QPushButton::clicked, this, &HardwareDock::RefreshPorts);

  connect_ = new QPushButton(tr("Connect"), parent);
  disconnect_ = new QPushButton(tr("Disconnect"), parent);
  disconnect_->setToolTip(tr("Close the link. The device's watchdog then turns its torques off."));
  connect(connect_, &QPushButton::clicked, this, [this] { ConnectLink(); });
  connect(disconnect_, &QPushButton::clicked, this, &HardwareDock::DisconnectLink);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(connect_);
  buttons->addWidget(disconnect_);
  link_form_ = form;
  form->addRow(tr("Line:"), kind_);
  form->addRow(tr("Address:"), address_stack_);
  form->addRow(buttons);
  RefreshPorts();
}

void HardwareDock::RefreshPorts() {
  const QString current = serial_port_->currentText();
  serial_port_->clear();
  for (const std::string& port : link_.ListSerialPorts()) {
    serial_port_->addItem(QString::fromStdString(port));
  }
  if (!current.isEmpty()) serial_port_->setCurrentText(current);
}

QString HardwareDock::address_text() const {
  if (kind_->currentIndex() == 0) {
    const QString text = udp_address_->text().trimmed();
    return text.startsWith(QLatin1String("udp://")) ? text : QStringLiteral("udp://") + text;
  }
  QString port = serial_port_->currentText().trimmed();
  if (port.startsWith(QLatin1String("serial:"))) port = port.mid(7);
  return QStringLiteral("serial:%1?baud=%2").arg(port, baud_->currentText());
}

void HardwareDock::SetAddressText(const QString& text) {
  if (text.startsWith(QLatin1String("serial:"))) {
    kind_->setCurrentIndex(1);
    QString port = text.mid(7);
    const qsizetype query = port.indexOf(QLatin1Char('?'));
    if (query >= 0) {
      const QString baud = port.mid(query).section(QLatin1Char('='), 1);
      port = port.left(query);
      if (!baud.isEmpty()) baud_->setCurrentText(baud);
    }
    serial_port_->setCurrentText(port);
  } else {
    kind_->setCurrentIndex(0);
    udp_address_->setText(text.startsWith(QLatin1String("udp://")) ? text.mid(6) : text);
  }
}

bool HardwareDock::ConnectLink() {
  std::string error;
  const std::optional<bps::link::LinkAddress> address =
      bps::link::ParseLinkAddress(address_text().toStdString(), &error);
  if (!address) {
    Note(tr("Cannot connect: %1").arg(QString::fromStdString(error)), true);
    return false;
  }
  asked_to_connect_ = true;
  link_.Connect(*address);
  Note(tr("Connecting to %1…").arg(QString::fromStdString(address->ToString())), false);
  ShowHealth(link_.health());
  return true;
}

void HardwareDock::DisconnectLink() {
  asked_to_connect_ = false;
  link_.Disconnect();
  Note(tr("Disconnected."), false);
  ShowHealth(link_.health());
}

void HardwareDock::EmergencyStop() {
  // Not connected, nothing to stop: a stray press must not e-stop the next device connected.
  // (While the link is lost or connecting it is sent: the client delivers it once back.)
  if (health_.link == LinkState::kDisconnected) return;
  // First the stop, then the display: nothing stands between the press and the link.
  link_.EmergencyStop();
  if (estop_->state() != bps::widgets::EStopButton::State::kLatched) {
    estop_->SetState(bps::widgets::EStopButton::State::kRequested);
  }
  Note(tr("EMERGENCY STOP sent; it is re-sent until the device confirms zero torque."), true);
}

bool HardwareDock::ClearFaultConfirmed() {
  const bool yes = confirm_(
      this, tr("Clear fault"),
      tr("Clear the device's fault or emergency stop?\n\nThe device goes to idle with its motors "
         "off; nothing moves until you press Enable. Make sure the robot and its workspace are "
         "safe first."));
  if (!yes) {
    Note(tr("Clear fault cancelled; the device stays stopped."), false);
    return false;
  }
  link_.ClearFault(bridge_->Recorder(tr("Clear fault")));
  return true;
}

void HardwareDock::RunTestEpisode() {
  bps::link::SetGains gains;
  gains.law = bps::link::ControlLaw::kPlainPd;
  gains.kp_x = gains.kp_y = test_kp_->value();
  gains.kd_x = gains.kd_y = test_kd_->value();
  gains.noise_sd = 0.0;
  bps::link::StartEpisode start;
  start.episode_id = next_episode_id_++;
  start.ticks = 5 * (health_.limits.control_rate_hz > 0 ? health_.limits.control_rate_hz : 1000);
  start.noise_seed = start.episode_id;
  telemetry_->SetReference(start.reference);
  link_.SetGains(gains, bridge_->Recorder(tr("Set gains")));
  link_.StartEpisode(start, bridge_->Recorder(tr("Start episode")));
  running_episode_ = start.episode_id;
}

void HardwareDock::Poll() {
  HardwareBridge::Batch batch = bridge_->Take();
  for (const bps::link::Telemetry& frame : batch.telemetry) {
    telemetry_->AddTelemetry(frame);
    if (frame.episode_id != 0) running_episode_ = frame.episode_id;
  }
  for (const bps::link::EpisodeEnd& end : batch.episode_ends) {
    const QString cause = FaultText(end.cause);
    Note(tr("Episode %1 ended: %2 after %3 ticks%4")
             .arg(end.episode_id)
             .arg(QString::fromLatin1(bps::link::EpisodeResultName(end.result)))
             .arg(end.ticks_run)
             .arg(cause.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(cause)),
         end.result == bps::link::EpisodeResult::kFailed ||
             end.result == bps::link::EpisodeResult::kAborted);
  }
  for (const CommandNote& note : batch.commands) {
    if (note.result.ok()) {
      Note(tr("%1: done (device %2)").arg(note.command, DeviceStateText(note.result.state)),
           false);
    } else if (!note.result.acknowledged) {
      Note(tr("%1: no answer from the device").arg(note.command), true);
    } else {
      Note(tr("%1 refused: %2 (device %3)")
               .arg(note.command, QString::fromLatin1(bps::link::AckResultName(note.result.result)),
                    DeviceStateText(note.result.state)),
           true);
    }
  }
  if (!batch.estop_acks.empty()) {
    Note(tr("EMERGENCY STOP confirmed by the device in %1 ms: torques zero, latched.")
             .arg(batch.estop_acks.back().latency_ms(), 0, 'f', 1),
         true);
  }
  // Rates change every second without a state change: read the snapshot each poll.
  ShowHealth(batch.health ? *batch.health : link_.health());
}

void HardwareDock::ShowHealth(const bps::link::LinkHealth& health) {
  const bool was = health_.link != LinkState::kDisconnected;
  health_ = health;
  const QString address = QString::fromStdString(health.address);
  link_label_->setText(address.isEmpty() ? LinkStateText(health.link)
                                         : tr("%1 — %2").arg(LinkStateText(health.link), address));
  if (health.link == LinkState::kDisconnected) {
    device_label_->setText(tr("—"));
  } else {
    QString device = DeviceStateText(health.device_state);
    if ((health.flags & bps::link::kFlagHomed) != 0) device += tr(", homed");
    const QString fault = FaultText(health.fault);
    if (!fault.isEmpty()) device += tr(" — %1").arg(fault);
    if (!health.device_name.empty()) {
      device = tr("%1: %2").arg(QString::fromStdString(health.device_name), device);
    }
    device_label_->setText(device);
  }
  rates_label_->setText(tr("%1 / %2")
                            .arg(health.frames_per_second_in, 0, 'f', 0)
                            .arg(health.frames_per_second_out, 0, 'f', 0));
  loss_label_->setText(tr("%1 %").arg(health.loss_percent, 0, 'f', 1));
  crc_label_->setText(tr("%1 / %2").arg(health.crc_errors).arg(health.truncated + health.other_drops));
  rtt_label_->setText(tr("%1 ms (max %2 ms)")
                          .arg(health.rtt_ms, 0, 'f', 1)
                          .arg(health.rtt_ms_max, 0, 'f', 1));
  problem_label_->setText(health.last_error.empty() ? tr("none")
                                                    : QString::fromStdString(health.last_error));
  problem_label_->setStyleSheet(health.last_error.empty() ? QString()
                                                          : QStringLiteral("color: #b00020;"));
  telemetry_->SetLimits(health.limits);

  using EState = bps::widgets::EStopButton::State;
  if (health.link == LinkState::kDisconnected) {
    estop_->SetState(EState::kDisconnected);
  } else if (health.device_state == DeviceState::kEStopped &&
             (health.flags & bps::link::kFlagTorqueZero) != 0 && !health.estop_pending) {
    estop_->SetState(EState::kLatched);
  } else if (health.estop_pending) {
    estop_->SetState(EState::kRequested);
  } else if (estop_->state() != EState::kRequested || health.device_state != DeviceState::kEStopped) {
    // A press not yet seen in the snapshot keeps "sending" until the snapshot catches up.
    if (estop_->state() != EState::kRequested) estop_->SetState(EState::kArmed);
  }
  UpdateButtons();
  const bool is = health_.link != LinkState::kDisconnected;
  poll_.setInterval(is ? kPollMs : kIdlePollMs);
  if (was != is) emit linkStateChanged(is);
}

void HardwareDock::UpdateButtons() {
  const bool linked = health_.link != LinkState::kDisconnected;
  const bool up = health_.link == LinkState::kConnected;
  const DeviceState state = health_.device_state;
  connect_->setEnabled(!linked);
  disconnect_->setEnabled(linked);
  kind_->setEnabled(!linked);
  address_stack_->setEnabled(!linked);
  enable_->setEnabled(up && state == DeviceState::kIdle);
  home_->setEnabled(up && state == DeviceState::kReady);
  stop_->setEnabled(up && (state == DeviceState::kRunning || state == DeviceState::kHoming));
  disable_->setEnabled(up && (state == DeviceState::kReady || state == DeviceState::kRunning ||
                              state == DeviceState::kHoming));
  clear_fault_->setEnabled(up && (state == DeviceState::kFaulted ||
                                  state == DeviceState::kEStopped));
  test_episode_->setEnabled(up && state == DeviceState::kReady &&
                            (health_.flags & bps::link::kFlagHomed) != 0);
  tune_->setEnabled(up && tuning_allowed_);
  resume_->setEnabled(up && tuning_allowed_);
  // While linked the address cannot change: its rows give their room to the telemetry.
  link_form_->setRowVisible(kind_, !linked);
  link_form_->setRowVisible(address_stack_, !linked);
}

void HardwareDock::SetTuningAllowed(bool allowed) {
  tuning_allowed_ = allowed;
  UpdateButtons();
}

void HardwareDock::SetSessionStatus(const QString& text, bool problem) {
  session_label_->setText(text);
  session_label_->setStyleSheet(problem ? QStringLiteral("color: #b00020;") : QString());
}

void HardwareDock::Note(const QString& text, bool problem) {
  note_label_->setText(text);
  note_label_->setStyleSheet(problem ? QStringLiteral("color: #b00020;") : QString());
}

QString HardwareDock::health_text(const QString& row) const {
  if (row == QLatin1String("link")) return link_label_->text();
  if (row == QLatin1String("device")) return device_label_->text();
  if (row == QLatin1String("rates")) return rates_label_->text();
  if (row == QLatin1String("loss")) return loss_label_->text();
  if (row == QLatin1String("crc")) return crc_label_->text();
  if (row == QLatin1String("rtt")) return rtt_label_->text();
  if (row == QLatin1String("problem")) return problem_label_->text();
  if (row == QLatin1String("note")) return note_label_->text();
  return QString();
}

bool HardwareDock::connected() const { return health_.link == LinkState::kConnected; }

}  // namespace bps::workbench

#include <QDockWidget>
#include <QMainWindow>
#include <QMenu>
#include <QScrollArea>

namespace bps::workbench {

QDockWidget* AddHardwareDock(QMainWindow& window, HardwareDock* dock, QMenu* view_menu) {
  auto* frame = new QDockWidget(HardwareDock::tr("Hardware"), &window);
  frame->setObjectName(QStringLiteral("hardware_dock"));
  auto* scroll = new QScrollArea(frame);
  scroll->setWidgetResizable(true);
  // The contents wrap to the dock's width: a sideways scroll would hide the right-hand buttons
  // (Clear fault among them).
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setWidget(dock);
  frame->setWidget(scroll);
  frame->setMinimumWidth(460);
  window.addDockWidget(Qt::RightDockWidgetArea, frame);
  if (view_menu != nullptr) view_menu->addAction(frame->toggleViewAction());
  QObject::connect(dock, &HardwareDock::linkStateChanged, frame, [frame](bool linked) {
    frame->setFeatures(linked ? QDockWidget::DockWidgetMovable
                              : QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetClosable |
                                    QDockWidget::DockWidgetFloatable);
    frame->toggleViewAction()->setEnabled(!linked);
    if (linked) {
      frame->show();
      frame->raise();
    }
  });
  return frame;
}

}  // namespace bps::workbench
