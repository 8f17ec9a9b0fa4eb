#include "hardware/estop_button.h"

#include <algorithm>

#include <QFont>
#include <QFontMetrics>
#include <QResizeEvent>

namespace bps::widgets {

EStopButton::EStopButton(QWidget* parent) : QPushButton(parent) {
  setObjectName(QStringLiteral("emergency_stop"));
  setMinimumHeight(72);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  QFont big = font();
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
  FitFont();
  setEnabled(state_ != State::kDisconnected);
  setToolTip(tr("Emergency stop: torques to zero at once, latched on the device until Clear "
                "fault and Enable. Shortcut %1, from any window of the workbench.")
                 .arg(key));
  setStyleSheet(QStringLiteral("QPushButton#emergency_stop { %1 border: 3px solid #4a0000; "
                               "border-radius: 8px; padding: 6px; }")
                    .arg(colours));
}

void EStopButton::resizeEvent(QResizeEvent* event) {
  QPushButton::resizeEvent(event);
  FitFont();
}

void EStopButton::FitFont() {
  // 1.6 times the application's font, smaller (down to its size) until every line fits.
  const double base = QFont().pointSizeF() > 0 ? QFont().pointSizeF() : 10.0;
  QFont fitted = font();
  const int room = std::max(40, width() - 24);
  for (double size = base * 1.6; size >= base; size -= 0.5) {
    fitted.setPointSizeF(size);
    const QFontMetrics metrics(fitted);
    int widest = 0;
    for (const QString& line : text().split(QLatin1Char('\n'))) {
      widest = std::max(widest, metrics.horizontalAdvance(line));
    }
    if (widest <= room) break;
  }
  if (fitted != font()) setFont(fitted);
}

}  // namespace bps::widgets
