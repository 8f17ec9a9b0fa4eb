#pragma once
/// The emergency stop's keyboard shortcut, application-wide: an event filter on the
/// application object sees every key event before any widget does, so the key works whichever
/// widget has focus (a text field, a spin box that would take the key, an open menu), in every
/// window, and also while a modal dialog is open (a QShortcut with Qt::ApplicationShortcut is
/// blocked by modal dialogs). The filter calls the action directly on the key press, before any
/// widget sees it; auto-repeats of a held key are ignored (one press, one stop; the link
/// re-sends the stop on its own until the device acknowledges it).
///
/// The key is F1 by default: the e-stop key of LinuxCNC, a single key on every keyboard that no
/// Qt widget uses for editing and that window managers leave alone (F12, Pause and Escape fail
/// one of these: drop-down terminals take F12, laptops lack Pause, dialogs need Escape).

#include <functional>

#include <QKeySequence>
#include <QObject>

namespace bps::widgets {

class EStopKeyFilter : public QObject {
  Q_OBJECT

 public:
  static QKeySequence DefaultKey() { return QKeySequence(Qt::Key_F1); }

  /// `action` runs on the GUI thread at each press of `key` (a single key, any modifiers
  /// accepted: a stop with Shift held is still a stop). Installs itself on the application.
  EStopKeyFilter(std::function<void()> action, QKeySequence key = DefaultKey(),
                 QObject* parent = nullptr);
  ~EStopKeyFilter() override;

  const QKeySequence& key() const { return key_; }
  /// Presses acted on so far.
  long long presses() const { return presses_; }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  std::function<void()> action_;
  QKeySequence key_;
  int key_code_ = 0;
  long long presses_ = 0;
};

}  // namespace bps::widgets
