#pragma once
/// Picks and builds the editor of one JSON key from the option schema (core/experiment/
/// option_schema.h) and the value itself, so that a key the schema does not know still gets a
/// generic editor: numbers -> NumberEditor, integers -> IntegerEditor, strings with choices ->
/// ChoiceEditor, arrays -> MatrixEditor, boxes -> BoxEditor, other strings -> TextEditor.

#include <QJsonValue>
#include <QString>
#include <QStringList>

#include "experiment/schema/option_schema.h"
#include "forms/option_editor.h"

namespace bps::widgets {

/// What the editors need to know about the experiment beyond their own value.
struct EditorContext {
  QStringList states;       ///< the plant's state names, for boxes and state choices
  QStringList state_units;  ///< their SI units as the schema writes them ("rad"), same length, "" where unknown
};

/// The editor for `path` holding `value`, described by `info` (DescribeOption(path, type)).
OptionEditor* MakeOptionEditor(const QString& path, const QJsonValue& value,
                               const bps::OptionInfo& info, const EditorContext& context,
                               QWidget* parent = nullptr);

/// The text a form shows for an option: the translated label, or the key for an unknown one.
QString OptionLabel(const bps::OptionInfo& info);

}  // namespace bps::widgets
