#pragma once
/// The core's names (std::string) as Qt strings for labels, columns and legends.

#include <string>
#include <vector>

#include <QStringList>

namespace bps::workbench {

inline QStringList ToQStringList(const std::vector<std::string>& names) {
  QStringList list;
  list.reserve(static_cast<qsizetype>(names.size()));
  for (const std::string& name : names) list.append(QString::fromStdString(name));
  return list;
}

}  // namespace bps::workbench
