#pragma once
/// The user-interface language: English (the source strings) or Turkish (translations/bps_tr.ts,
/// compiled into the application as :/i18n/bps_tr.qm). The choice is stored in the settings and
/// applied at start-up (the settings dialog says "applies on restart").

#include <QString>
#include <QStringList>

class QCoreApplication;

namespace bps::workbench {

/// The languages offered: language codes, "en" first.
QStringList AvailableLanguages();
/// The language's own name for the menu ("English", "Türkçe").
QString LanguageDisplayName(const QString& code);

/// The stored choice, or "" when none was made (then the system locale decides).
QString StoredLanguage();
void StoreLanguage(const QString& code);

/// The code to use: `requested` if non-empty and known, else the stored one, else the system
/// locale's language if available, else "en".
QString ResolveLanguage(const QString& requested);

/// Installs the application's and Qt's own translators for `code` on `application` (for "en"
/// nothing is installed). Returns false if the application's catalogue could not be loaded.
bool InstallTranslations(QCoreApplication& application, const QString& code);

}  // namespace bps::workbench
