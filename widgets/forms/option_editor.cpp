#include "forms/option_editor.h"

#include "forms/experiment_json.h"

#include <algorithm>
#include <limits>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleValidator>
#include <QHBoxLayout>
#include <QJsonArray>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QRegularExpressionValidator>
#include <QSpinBox>

namespace bps::widgets {

namespace {

// The frame is always 2 px wide so that marking an editor does not move the form.
constexpr char kValidStyle[] = "QFrame#optionEditor { border: 2px solid transparent; }";
constexpr char kInvalidStyle[] =
    "QFrame#optionEditor { border: 2px solid #c62828; border-radius: 3px; }";

// Shortest text that reads back to the same double, in the C locale (files are C locale).
QString FormatNumber(double value) {
  return QString::number(value, 'g', QLocale::FloatingPointShortest);
}

// A converted value at 12 significant digits: 10 deg, not the 10.000000000000002 that pi/18 rad
// converts to. Only what is shown is rounded; an untouched field gives back the stored value.
QString FormatConverted(double value) {
  return QLocale::c().toString(value, 'g', 12);
}

constexpr double kDegreesPerRadian = 57.295779513082320876798;  // 180 / pi

}  // namespace

OptionEditor::OptionEditor(const QString& path, const QString& tooltip, QWidget* parent)
    : QFrame(parent), path_(path), tooltip_(tooltip) {
  setObjectName(QStringLiteral("optionEditor"));
  setStyleSheet(QLatin1String(kValidStyle));
  setToolTip(tooltip_);
}

void OptionEditor::SetError(const QString& message) {
  if (message == error_) return;
  error_ = message;
  setStyleSheet(QLatin1String(error_.isEmpty() ? kValidStyle : kInvalidStyle));
  UpdateToolTip();
}

void OptionEditor::SetValueTip(const QString& value) {
  if (value == value_tip_) return;
  value_tip_ = value;
  UpdateToolTip();
}

void OptionEditor::UpdateToolTip() {
  QStringList parts;
  for (const QString* part : {&error_, &value_tip_, &tooltip_}) {
    if (!part->isEmpty()) parts << *part;
  }
  setToolTip(parts.join(QStringLiteral("\n\n")));
}

DisplayUnit DisplayUnitFor(const std::string& si_unit) {
  if (si_unit == "rad") return {OptionEditor::tr("deg"), kDegreesPerRadian};
  if (si_unit == "rad/s") return {OptionEditor::tr("deg/s"), kDegreesPerRadian};
  return {TranslateSchema(si_unit), 1.0};
}

void OptionEditor::SetContent(QWidget* content, const QString& unit) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(content, 1);
  if (!unit.isEmpty()) layout->addWidget(new QLabel(unit, this));
}

NumberEditor::NumberEditor(const QString& path, const QString& tooltip,
                           const DisplayUnit& display, double value, QWidget* parent)
    : OptionEditor(path, tooltip, parent),
      scale_(display.scale),
      stored_(value),
      shown_text_(scale_ == 1.0 ? FormatNumber(value) : FormatConverted(value * scale_)),
      edit_(new QLineEdit(shown_text_, this)) {
  auto* validator = new QDoubleValidator(edit_);
  validator->setLocale(QLocale::c());
  validator->setNotation(QDoubleValidator::ScientificNotation);
  edit_->setValidator(validator);
  edit_->setCursorPosition(0);  // a long number shows its first digits
  SetContent(edit_, display.unit);
  connect(edit_, &QLineEdit::textEdited, this, &OptionEditor::edited);
}

std::optional<QJsonValue> NumberEditor::Value(QString* problem) const {
  if (edit_->text() == shown_text_) return QJsonValue(stored_);
  bool ok = false;
  const double shown = QLocale::c().toDouble(edit_->text().trimmed(), &ok);
  if (!ok) {
    *problem = tr("not a number: '%1'").arg(edit_->text());
    return std::nullopt;
  }
  return QJsonValue(shown / scale_);
}

IntegerEditor::IntegerEditor(const QString& path, const QString& tooltip, const QString& unit,
                             int value, int minimum, QWidget* parent)
    : OptionEditor(path, tooltip, parent), spin_(new QSpinBox(this)) {
  spin_->setRange(std::min({0, minimum, value}), std::numeric_limits<int>::max());
  spin_->setValue(value);
  spin_->setGroupSeparatorShown(true);
  if (!unit.isEmpty()) spin_->setSuffix(QStringLiteral(" ") + unit);
  SetContent(spin_, QString());
  // valueChanged fires for typing and the arrows; programmatic setValue happens only above.
  connect(spin_, &QSpinBox::valueChanged, this, &OptionEditor::edited);
}

std::optional<QJsonValue> IntegerEditor::Value(QString*) const {
  return QJsonValue(spin_->value());
}

FlagEditor::FlagEditor(const QString& path, const QString& tooltip, bool value, QWidget* parent)
    : OptionEditor(path, tooltip, parent), check_(new QCheckBox(this)) {
  check_->setChecked(value);
  SetContent(check_, QString());
  // clicked, not toggled: only the user's changes are edits.
  connect(check_, &QCheckBox::clicked, this, &OptionEditor::edited);
}

std::optional<QJsonValue> FlagEditor::Value(QString*) const {
  return QJsonValue(check_->isChecked());
}

TextEditor::TextEditor(const QString& path, const QString& tooltip, Mode mode,
                       const QJsonValue& value, QWidget* parent)
    : OptionEditor(path, tooltip, parent), mode_(mode), edit_(new QLineEdit(this)) {
  if (mode_ == Mode::kList) {
    QStringList items;
    for (const QJsonValue& item : value.toArray()) items << item.toString();
    edit_->setText(items.join(QStringLiteral(", ")));
  } else if (mode_ == Mode::kUnsigned) {
    edit_->setText(QString::number(value.toInteger()));
    // Up to 20 digits: every std::uint64_t.
    edit_->setValidator(new QRegularExpressionValidator(
        QRegularExpression(QStringLiteral("[0-9]{1,20}")), edit_));
  } else {
    edit_->setText(value.toString());
  }
  // A long text (a description) shows its start, and the whole of it in the tooltip.
  edit_->setCursorPosition(0);
  if (mode_ != Mode::kUnsigned) {
    SetValueTip(edit_->text());
    connect(edit_, &QLineEdit::textChanged, this, &OptionEditor::SetValueTip);
  }
  SetContent(edit_, QString());
  connect(edit_, &QLineEdit::textEdited, this, &OptionEditor::edited);
}

std::optional<QJsonValue> TextEditor::Value(QString* problem) const {
  const QString text = edit_->text();
  if (mode_ == Mode::kText) return QJsonValue(text);
  if (mode_ == Mode::kList) {
    QJsonArray items;
    for (const QString& item : text.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
      items.append(item.trimmed());
    }
    return QJsonValue(items);
  }
  // QJsonValue holds integers as qint64: seeds up to 2^63 - 1 survive exactly.
  bool ok = false;
  const qint64 value = text.toLongLong(&ok);
  if (!ok || value < 0) {
    *problem = tr("expected a whole number from 0 to %1, got '%2'")
                   .arg(std::numeric_limits<qint64>::max())
                   .arg(text);
    return std::nullopt;
  }
  return QJsonValue(value);
}

ChoiceEditor::ChoiceEditor(const QString& path, const QString& tooltip, const QStringList& values,
                           const QStringList& labels, const QStringList& tips,
                           const QString& value, QWidget* parent)
    : OptionEditor(path, tooltip, parent), combo_(new QComboBox(this)) {
  for (qsizetype i = 0; i < values.size(); ++i) {
    combo_->addItem(i < labels.size() ? labels[i] : values[i], values[i]);
    if (i < tips.size() && !tips[i].isEmpty()) {
      combo_->setItemData(static_cast<int>(i), tips[i], Qt::ToolTipRole);
    }
  }
  if (combo_->findData(value) < 0) combo_->addItem(value, value);
  combo_->setCurrentIndex(combo_->findData(value));
  SetContent(combo_, QString());
  connect(combo_, &QComboBox::activated, this, &OptionEditor::edited);
}

std::optional<QJsonValue> ChoiceEditor::Value(QString*) const {
  return QJsonValue(combo_->currentData().toString());
}

bool ChoiceEditor::Choose(const QString& value) {
  const int index = combo_->findData(value);
  if (index < 0) return false;
  combo_->setCurrentIndex(index);
  emit edited();
  return true;
}

}  // namespace bps::widgets
