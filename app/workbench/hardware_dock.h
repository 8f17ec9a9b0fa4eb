#pragma once
/// The Hardware dock (issue 15, point 5): choose the link (a serial port from the list, with a
/// refresh, or a UDP address), connect and disconnect, watch the link's health and the device's
/// state, command the device (Enable, Home, Stop, Disable, Clear fault, a test episode) and see
/// the live telemetry of the running episode; above all the EMERGENCY STOP.
///
/// Threads: the link's handlers run on its I/O thread and only fill a HardwareBridge; this
/// widget takes the bridge's batch on its own poll timer (kPollMs, ~33 Hz: the telemetry is
/// redrawn at >= 25 Hz) and never calls anything of the link that blocks. The e-stop, from the
/// button or the application-wide key (EStopKeyFilter), calls HardwareLink::EmergencyStop()
/// directly in the press handler; the display follows from the acknowledgement.

#include <functional>
#include <memory>

#include <QString>
#include <QTimer>
#include <QWidget>

#include "hardware_bridge.h"
#include "hardware_link.h"

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QStackedWidget;

namespace bps::widgets {
class EStopButton;
class EStopKeyFilter;
class TelemetryPanel;
}  // namespace bps::widgets

namespace bps::workbench {

class HardwareDock : public QWidget {
  Q_OBJECT

 public:
  /// The poll period while a link is up or trying (>= 25 Hz for the telemetry), and while not.
  static constexpr int kPollMs = 30;
  static constexpr int kIdlePollMs = 250;
  /// Asks the operator to confirm `question` (Yes/No, No the default); replaceable for tests.
  using Confirm = std::function<bool(QWidget* parent, const QString& title, const QString& text)>;

  /// `link` must outlive the dock.
  explicit HardwareDock(HardwareLink& link, QWidget* parent = nullptr);
  ~HardwareDock() override;

  /// The address typed or chosen, in the form users write ("udp://127.0.0.1:47000",
  /// "serial:/dev/ttyUSB0?baud=921600").
  QString address_text() const;
  void SetAddressText(const QString& text);
  /// Parses the address and connects; false with the reason shown in the dock.
  bool ConnectLink();
  void DisconnectLink();
  /// The e-stop: what the button and the shortcut do.
  void EmergencyStop();
  /// Clear fault, after the operator's confirmation; false if they declined.
  bool ClearFaultConfirmed();
  void SetConfirm(Confirm confirm) { confirm_ = std::move(confirm); }
  /// Takes the bridge's batch now (the poll timer's work; tests call it to avoid waiting).
  void Poll();

  HardwareBridge& bridge() { return *bridge_; }
  bps::widgets::EStopButton* estop_button() const { return estop_; }
  bps::widgets::EStopKeyFilter* estop_keys() const { return keys_.get(); }
  bps::widgets::TelemetryPanel* telemetry() const { return telemetry_; }
  /// The labels' texts, for tests: "link", "device", "rates", "loss", "crc", "rtt", "problem".
  QString health_text(const QString& row) const;
  QPushButton* clear_fault_button() const { return clear_fault_; }
  bool connected() const;

 signals:
  /// The link state changed (the main window shows the dock and forbids closing it while
  /// connected).
  void linkStateChanged(bool connected_or_trying);
  /// The operator asked for a tuning session: a new one (`resume` false) or a checkpointed one.
  void tuningRequested(bool resume);

 public:
  /// A line about the tuning session (iteration, the operator's message).
  void SetSessionStatus(const QString& text, bool problem);
  /// Whether a tuning session may be started (not while a run is active).
  void SetTuningAllowed(bool allowed);

 private:
  void BuildLinkGroup(QWidget* parent, QFormLayout* form);
  void ShowHealth(const bps::link::LinkHealth& health);
  void UpdateButtons();
  void RefreshPorts();
  void RunTestEpisode();
  void Note(const QString& text, bool problem);

  HardwareLink& link_;
  std::unique_ptr<HardwareBridge> bridge_;
  std::unique_ptr<bps::widgets::EStopKeyFilter> keys_;
  bps::link::LinkHealth health_;
  bool asked_to_connect_ = false;
  std::uint32_t next_episode_id_ = 1;
  std::uint32_t running_episode_ = 0;
  Confirm confirm_;
  QTimer poll_;

  bps::widgets::EStopButton* estop_ = nullptr;
  QComboBox* kind_ = nullptr;
  QStackedWidget* address_stack_ = nullptr;
  QLineEdit* udp_address_ = nullptr;
  QComboBox* serial_port_ = nullptr;
  QComboBox* baud_ = nullptr;
  QPushButton* refresh_ports_ = nullptr;
  QPushButton* connect_ = nullptr;
  QPushButton* disconnect_ = nullptr;
  QLabel* link_label_ = nullptr;
  QLabel* device_label_ = nullptr;
  QLabel* rates_label_ = nullptr;
  QLabel* loss_label_ = nullptr;
  QLabel* crc_label_ = nullptr;
  QLabel* rtt_label_ = nullptr;
  QLabel* problem_label_ = nullptr;
  QPushButton* enable_ = nullptr;
  QPushButton* home_ = nullptr;
  QPushButton* stop_ = nullptr;
  QPushButton* disable_ = nullptr;
  QPushButton* clear_fault_ = nullptr;
  QDoubleSpinBox* test_kp_ = nullptr;
  QDoubleSpinBox* test_kd_ = nullptr;
  QPushButton* test_episode_ = nullptr;
  QLabel* note_label_ = nullptr;
  QPushButton* tune_ = nullptr;
  QPushButton* resume_ = nullptr;
  QLabel* session_label_ = nullptr;
  QFormLayout* link_form_ = nullptr;
  bool tuning_allowed_ = true;
  bps::widgets::TelemetryPanel* telemetry_ = nullptr;
};

}  // namespace bps::workbench

class QMainWindow;
class QMenu;
class QDockWidget;

namespace bps::workbench {

/// Adds the Hardware dock to `window` on the right, with its toggle in `view_menu`. While the
/// link is up (or trying) the dock cannot be closed, and it is shown and raised, so that the
/// emergency stop stays in view; when disconnected it may be closed like any dock.
QDockWidget* AddHardwareDock(QMainWindow& window, HardwareDock* dock, QMenu* view_menu);

}  // namespace bps::workbench
