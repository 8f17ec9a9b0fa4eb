#pragma once
/// Names the application uses for QSettings, its windows and its translations.

#include <QString>

namespace bps::workbench {

inline constexpr const char* kOrganisationName = "bps";
inline constexpr const char* kApplicationName = "bps-workbench";

/// QSettings keys.
inline constexpr const char* kLanguageKey = "language";          ///< "en", "tr" or "" (system)
inline constexpr const char* kRecentFilesKey = "recent_files";   ///< QStringList, newest first
inline constexpr const char* kGeometryKey = "main_window/geometry";
inline constexpr const char* kWindowStateKey = "main_window/state";

}  // namespace bps::workbench
