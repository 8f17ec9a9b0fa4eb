#include "language.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

#include "workbench_info.h"

namespace bps::workbench {

QStringList AvailableLanguages() { return {QStringLiteral("en"), QStringLiteral("tr")}; }

QString LanguageDisplayName(const QString& code) {
  if (code == QLatin1String("tr")) return QStringLiteral("Türkçe");
  return QStringLiteral("English");
}

QString StoredLanguage() {
  QSettings settings;
  return settings.value(kLanguageKey).toString();
}

void StoreLanguage(const QString& code) {
  QSettings settings;
  settings.setValue(kLanguageKey, code);
}

QString ResolveLanguage(const QString& requested) {
  const QStringList known = AvailableLanguages();
  if (known.contains(requested)) return requested;
  const QString stored = StoredLanguage();
  if (known.contains(stored)) return stored;
  const QString system = QLocale::system().name().section(QLatin1Char('_'), 0, 0);
  if (known.contains(system)) return system;
  return QStringLiteral("en");
}

bool InstallTranslations(QCoreApplication& application, const QString& code) {
  if (code == QLatin1String("en")) return true;
  // Parented to the application: they live as long as it does.
  auto* own = new QTranslator(&application);
  if (!own->load(QStringLiteral(":/i18n/bps_%1.qm").arg(code))) {
    delete own;
    return false;
  }
  application.installTranslator(own);
  // Qt's own strings (standard buttons, file dialogs), from Debian's qt6-translations-l10n.
  auto* qt = new QTranslator(&application);
  if (qt->load(QLocale(code), QStringLiteral("qtbase"), QStringLiteral("_"),
               QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
    application.installTranslator(qt);
  } else {
    delete qt;
  }
  return true;
}

}  // namespace bps::workbench
