#pragma once
// Reading what a command-line run wrote, for the end-to-end tests.

#include <QJsonObject>
#include <QString>
#include <QStringList>

namespace bps::testing {

/// The file's lines without their line ends (CRLF or LF) and without the empty piece after the
/// last line end; empty if the file cannot be read.
QStringList ReadLines(const QString& path);

/// The file's top-level JSON object; empty if it cannot be read or parsed.
QJsonObject ReadJson(const QString& path);

}  // namespace bps::testing
