#include "hardware/estop_button.h"

#include <QFont>

namespace bps::widgets {

EStopButton::EStopButton(QWidget* parent) : QPushButton(parent) {
  setObjectName(QStringLiteral("emergency_stop"));
  setMinimumHeight(72);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  QFont big = font();
  big.setPointSizeF(big.pointSizeF() * 1.6);
  big.setBold(true);
  setFont(big);
  // pressed, not clicked: the stop must not wait for the mouse button to come up.
  connect(this, &QPushButton::pressed, this, &EStopButton::emergencyStop);
  Restyle();
}

void EStopButton::SetShortcutText(const QKeySequence& keys) {
  keys_ = keys;
  Restyle();
}

void EStopButton::SetState(State state) {
  if (state == state_) return;
  state_ = state;
  Restyle();
}

void EStopButton::Restyle() {
  const QString key = keys_.toString(QKeySequence::NativeText);
  QString text;
  QString colours;
  switch (state_) {
    case State::kDisconnected:
      text = tr("EMERGENCY STOP\nno device connected");
      colours = QStringLiteral("background: #9e9e9e; color: #eeeeee;");
      break;
    case State::kArmed:
      text = key.isEmpty() ? tr("EMERGENCY STOP") : tr("EMERGENCY STOP  [%1]").arg(key);
      colours = QStringLiteral("background: #d50000; color: white;");
      break;
    case State::kRequested:
      text = tr("EMERGENCY STOP\nsending… waiting for the device");
      colours = QStringLiteral("background: #ff6d00; color: white;");
      break;
    case State::kLatched:
      text = tr("E-STOPPED (latched)\ntorques zero · Clear fault, then Enable");
      colours = QStringLiteral("background: #7f0000; color: white;");
      break;
  }
  setText(text);
  setEnabled(state_ != State::kDisconnected);
  setToolTip(tr("Emergency stop: torques to zero at once, latched on the device until Clear "
                "fault and Enable. Shortcut %1, from any window of the workbench.")
                 .arg(key));
  setStyleSheet(QStringLiteral("QPushButton#emergency_stop { %1 border: 3px solid #4a0000; "
                               "border-radius: 8px; padding: 6px; }")
                    .arg(colours));
}

}  // namespace bps::widgets
