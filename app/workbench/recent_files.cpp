#include "recent_files.h"

#include <QFileInfo>
#include <QSettings>

#include "workbench_info.h"

namespace bps::workbench {

QStringList RecentFiles() {
  QSettings settings;
  QStringList files;
  for (const QString& path : settings.value(kRecentFilesKey).toStringList()) {
    if (QFileInfo::exists(path) && !files.contains(path)) files.append(path);
  }
  return files;
}

void AddRecentFile(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  QStringList files = RecentFiles();
  files.removeAll(absolute);
  files.prepend(absolute);
  while (files.size() > kMaxRecentFiles) files.removeLast();
  QSettings settings;
  settings.setValue(kRecentFilesKey, files);
}

void ClearRecentFiles() {
  QSettings settings;
  settings.remove(kRecentFilesKey);
}

}  // namespace bps::workbench
