#include "forms/editor_factory.h"

#include <cmath>
#include <limits>

#include <QJsonArray>

#include "forms/experiment_json.h"
#include "forms/table_editors.h"

namespace bps::widgets {

namespace {

using Kind = bps::OptionEditorKind;

// The kind the JSON value itself suggests, for keys the schema leaves to kAuto or does not know.
Kind KindOfValue(const QJsonValue& value) {
  if (value.isDouble()) return Kind::kNumber;
  if (value.isBool()) return Kind::kFlag;
  if (value.isObject()) return Kind::kBox;
  if (value.isArray()) {
    const QJsonArray array = value.toArray();
    if (!array.isEmpty() && array.first().isArray()) return Kind::kMatrix;
    if (!array.isEmpty() && array.first().isString()) return Kind::kTextList;
    return Kind::kVector;
  }
  return Kind::kText;
}

bool FitsInt(const QJsonValue& value) {
  const double number = value.toDouble();
  return value.isDouble() && std::floor(number) == number &&
         std::abs(number) <= std::numeric_limits<int>::max();
}

OptionEditor* MakeChoice(const QString& path, const QJsonValue& value, const bps::OptionInfo& info,
                         const QString& tooltip, QWidget* parent) {
  QStringList values;
  QStringList labels;
  QStringList tips;
  // A section's type: the types' own labels and meanings.
  if (path.endsWith(QStringLiteral(".type"))) {
    const std::string section = path.section(QLatin1Char('.'), 0, 0).toStdString();
    for (const bps::TypeInfo& type : bps::SectionTypes(section)) {
      values << QString::fromStdString(type.name);
      labels << TranslateSchema(type.label);
      tips << TranslateSchema(type.tooltip);
    }
  } else {
    for (const std::string& choice : info.choices) values << QString::fromStdString(choice);
  }
  return new ChoiceEditor(path, tooltip, values, labels, tips, value.toString(), parent);
}

}  // namespace

QString OptionLabel(const bps::OptionInfo& info) {
  return info.known ? TranslateSchema(info.label) : QString::fromStdString(info.label);
}

OptionEditor* MakeOptionEditor(const QString& path, const QJsonValue& value,
                               const bps::OptionInfo& info, const EditorContext& context,
                               QWidget* parent) {
  const QString tooltip = TranslateSchema(info.tooltip);
  const QString unit = TranslateSchema(info.unit);
  Kind kind = info.kind == Kind::kAuto ? KindOfValue(value) : info.kind;
  // A value of another JSON type than the schema expects (only from a hand-made document)
  // gets the editor its value suggests, so that nothing is lost.
  if ((kind == Kind::kNumber || kind == Kind::kInteger || kind == Kind::kUnsigned) &&
      !value.isDouble()) {
    kind = KindOfValue(value);
  }
  if (kind == Kind::kInteger && !FitsInt(value)) kind = Kind::kNumber;
  if (kind == Kind::kFlag && !value.isBool()) kind = KindOfValue(value);
  switch (kind) {
    case Kind::kNumber:
      return new NumberEditor(path, tooltip, DisplayUnitFor(info.unit), value.toDouble(),
                              parent);
    case Kind::kInteger: {
      const int minimum = std::isnan(info.minimum) ? 0 : static_cast<int>(info.minimum);
      return new IntegerEditor(path, tooltip, unit, value.toInt(), minimum, parent);
    }
    case Kind::kUnsigned:
      return new TextEditor(path, tooltip, TextEditor::Mode::kUnsigned, value, parent);
    case Kind::kTextList:
      return new TextEditor(path, tooltip, TextEditor::Mode::kList, value, parent);
    case Kind::kChoice:
      return MakeChoice(path, value, info, tooltip, parent);
    case Kind::kStateChoice:
      return new ChoiceEditor(path, tooltip, context.states, {}, {}, value.toString(), parent);
    case Kind::kVector:
    case Kind::kMatrix:
      return new MatrixEditor(path, tooltip, value, info.symmetric, parent);
    case Kind::kFlag:
      return new FlagEditor(path, tooltip, value.toBool(), parent);
    case Kind::kBox:
      return new BoxEditor(path, tooltip, value, context.states, context.state_units, parent);
    case Kind::kAuto:
    case Kind::kText:
      break;
  }
  return new TextEditor(path, tooltip, TextEditor::Mode::kText, value, parent);
}

}  // namespace bps::widgets
