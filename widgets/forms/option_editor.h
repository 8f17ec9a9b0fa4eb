#pragma once
/// The editors of an experiment form: one per JSON key, each showing its value, the unit and
/// the schema's meaning in a tooltip, and marking itself when the experiment's check names its
/// path (a red frame and the message in the tooltip). Built by MakeOptionEditor
/// (editor_factory.h); the tables live in table_editors.h.

#include <optional>
#include <string>

#include <QFrame>
#include <QJsonValue>
#include <QString>
#include <QStringList>

class QCheckBox;
class QComboBox;
class QLineEdit;
class QSpinBox;

namespace bps::widgets {

class OptionEditor : public QFrame {
  Q_OBJECT

 public:
  /// `path` is the JSON path ("plant.pole_length"); `tooltip` the translated meaning.
  OptionEditor(const QString& path, const QString& tooltip, QWidget* parent = nullptr);

  const QString& path() const { return path_; }
  /// The value to write back, or nullopt with *problem set when the text is not a value of
  /// this kind ("not a number: '1e'"); the form reports it as "PATH: problem".
  virtual std::optional<QJsonValue> Value(QString* problem) const = 0;

  /// Marks the editor invalid with `message` (red frame, message first in the tooltip), or
  /// clears the mark with an empty message.
  void SetError(const QString& message);
  bool has_error() const { return !error_.isEmpty(); }
  const QString& error() const { return error_; }
  /// The whole value as text for the tooltip (a long description is cut off in its field);
  /// empty for none. The tooltip reads: error, value, meaning.
  void SetValueTip(const QString& value);

 signals:
  /// The user changed the value (not emitted for programmatic changes).
  void edited();

 protected:
  /// Lays out `content` with the unit (if any) after it.
  void SetContent(QWidget* content, const QString& unit);

 private:
  void UpdateToolTip();

  QString path_;
  QString tooltip_;
  QString error_;
  QString value_tip_;
};

/// How a number is shown: in the unit a person thinks in (degrees for an angle), stored in
/// SI. shown = stored * scale.
struct DisplayUnit {
  QString unit;        ///< the label beside the field ("deg"), translated
  double scale = 1.0;  ///< shown per stored unit (180/pi for rad -> deg)
};

/// The display unit for a stored SI unit as the option schema writes it: "rad" -> deg,
/// "rad/s" -> deg/s; any other unit is shown as stored (scale 1, the translated label).
DisplayUnit DisplayUnitFor(const std::string& si_unit);

/// A real number: a line edit accepting C-locale numbers ("1e-3", "-0.5"), shown in
/// `display`'s unit (an angle of 0.17453292519943295 rad reads "10" deg) and given back in
/// the stored unit. An untouched field gives back the stored value exactly.
class NumberEditor : public OptionEditor {
  Q_OBJECT

 public:
  NumberEditor(const QString& path, const QString& tooltip, const DisplayUnit& display,
               double value, QWidget* parent = nullptr);
  std::optional<QJsonValue> Value(QString* problem) const override;
  QLineEdit* line_edit() const { return edit_; }

 private:
  double scale_;
  double stored_;       // the value given, in the stored unit
  QString shown_text_;  // the text first shown for it
  QLineEdit* edit_;
};

/// An int in a spin box. The range is wide on purpose (from min(0, minimum)), so an invalid
/// value such as a horizon of 0 can be typed and is reported by the check, not silently clamped.
class IntegerEditor : public OptionEditor {
  Q_OBJECT

 public:
  IntegerEditor(const QString& path, const QString& tooltip, const QString& unit, int value,
                int minimum, QWidget* parent = nullptr);
  std::optional<QJsonValue> Value(QString* problem) const override;
  QSpinBox* spin_box() const { return spin_; }

 private:
  QSpinBox* spin_;
};

/// true or false in a check box ("adaptive"). Toggling it may add or remove the keys that
/// depend on it: the form rebuilds its section (ExperimentForm).
class FlagEditor : public OptionEditor {
  Q_OBJECT

 public:
  FlagEditor(const QString& path, const QString& tooltip, bool value, QWidget* parent = nullptr);
  std::optional<QJsonValue> Value(QString* problem) const override;
  QCheckBox* check_box() const { return check_; }

 private:
  QCheckBox* check_;
};

/// Free text, an unsigned integer (digits only) or a comma-separated list of strings.
class TextEditor : public OptionEditor {
  Q_OBJECT

 public:
  enum class Mode { kText, kUnsigned, kList };
  TextEditor(const QString& path, const QString& tooltip, Mode mode, const QJsonValue& value,
             QWidget* parent = nullptr);
  std::optional<QJsonValue> Value(QString* problem) const override;
  QLineEdit* line_edit() const { return edit_; }

 private:
  Mode mode_;
  QLineEdit* edit_;
};

/// One of a list of values (a section's type, the resampling scheme, a state name). `labels`
/// and `tips` are shown for the values (same length as `values`, or empty for the values
/// themselves); a current value not in the list is kept as an extra entry, so nothing is lost.
class ChoiceEditor : public OptionEditor {
  Q_OBJECT

 public:
  ChoiceEditor(const QString& path, const QString& tooltip, const QStringList& values,
               const QStringList& labels, const QStringList& tips, const QString& value,
               QWidget* parent = nullptr);
  std::optional<QJsonValue> Value(QString* problem) const override;
  QComboBox* combo_box() const { return combo_; }
  /// Selects `value` as the user would (emits edited()); false when it is not offered.
  bool Choose(const QString& value);

 private:
  QComboBox* combo_;
};

}  // namespace bps::widgets
