#pragma once
/// The EMERGENCY STOP control (issue 15, point 5): a large red button that acts on the press
/// (mouse down, not release: one press is enough) and shows the latched state.
///
/// Its states, set by the owner from the link's health:
///   - not connected: disabled and grey ("no device connected"); there is nothing to stop;
///   - armed: red, "EMERGENCY STOP" and the shortcut;
///   - requested: the press is being re-sent until the device acknowledges it ("sending...");
///   - latched: the device acknowledged zero torque; dark red with "E-STOPPED (latched)" and how
///     to leave it (Clear fault, then Enable). It stays enabled: pressing again is harmless.
/// The keyboard shortcut is EStopKeyFilter's (estop_key_filter.h); the button shows its name.

#include <QKeySequence>
#include <QPushButton>

namespace bps::widgets {

class EStopButton : public QPushButton {
  Q_OBJECT

 public:
  enum class State { kDisconnected, kArmed, kRequested, kLatched };

  explicit EStopButton(QWidget* parent = nullptr);

  /// The shortcut named on the button (EStopKeyFilter's key).
  void SetShortcutText(const QKeySequence& keys);
  void SetState(State state);
  State state() const { return state_; }
  QSize minimumSizeHint() const override { return QSize(160, 72); }

 protected:
  /// The text's font shrinks to the button's width (a narrow dock, a longer language).
  void resizeEvent(QResizeEvent* event) override;

 signals:
  /// Emitted on the mouse press (or Space/Enter while focused), before release.
  void emergencyStop();

 private:
  void Restyle();
  void FitFont();

  State state_ = State::kDisconnected;
  QKeySequence keys_;
};

}  // namespace bps::widgets
