#pragma once
/// A duration as a person reads it in a status line: "42 s", "3 min 5 s", "1 h 20 min";
/// "?" for a negative (unknown) one. Translated (context "QObject").

#include <QString>

namespace bps::workbench {

QString FormatDuration(double seconds);

}  // namespace bps::workbench
