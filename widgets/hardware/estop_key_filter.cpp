#include "hardware/estop_key_filter.h"

#include <QCoreApplication>
#include <QKeyEvent>

namespace bps::widgets {

EStopKeyFilter::EStopKeyFilter(std::function<void()> action, QKeySequence key, QObject* parent)
    : QObject(parent), action_(std::move(action)), key_(std::move(key)) {
  key_code_ = key_.isEmpty() ? 0 : key_[0].key();
  if (QCoreApplication* application = QCoreApplication::instance()) {
    application->installEventFilter(this);
  }
}

EStopKeyFilter::~EStopKeyFilter() {
  if (QCoreApplication* application = QCoreApplication::instance()) {
    application->removeEventFilter(this);
  }
}

bool EStopKeyFilter::eventFilter(QObject* watched, QEvent* event) {
  const QEvent::Type type = event->type();
  if (type != QEvent::KeyPress && type != QEvent::ShortcutOverride &&
      type != QEvent::KeyRelease) {
    return QObject::eventFilter(watched, event);
  }
  auto* key_event = static_cast<QKeyEvent*>(event);
  if (key_code_ == 0 || key_event->key() != key_code_) return QObject::eventFilter(watched, event);
  // ShortcutOverride comes first: accepting it keeps Qt's shortcut map from taking the key, so
  // the key press follows, and is taken here. A filter on the application sees each event once
  // per receiver it is sent to; the press is acted on when it reaches its first receiver.
  event->accept();
  if (type == QEvent::KeyPress && !key_event->isAutoRepeat()) {
    ++presses_;
    if (action_) action_();
  }
  return true;
}

}  // namespace bps::widgets
