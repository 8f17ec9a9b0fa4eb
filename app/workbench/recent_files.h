#pragma once
/// The "Open recent" list: experiment files, newest first, at most kMaxRecentFiles, kept in the
/// settings so it survives restarts. Files that no longer exist are dropped when listed.

#include <QString>
#include <QStringList>

namespace bps::workbench {

inline constexpr int kMaxRecentFiles = 8;

QStringList RecentFiles();
/// Moves `path` (made absolute) to the front.
void AddRecentFile(const QString& path);
void ClearRecentFiles();

}  // namespace bps::workbench
