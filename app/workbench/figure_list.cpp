#include "figure_list.h"

#include <QCoreApplication>
#include <QStringList>

#include "figure_window.h"
#include "figures/figure_catalog.h"

namespace bps::workbench {
namespace {

QString Tr(const char* text) { return QCoreApplication::translate("FigureList", text); }

QString Joined(const std::vector<std::string>& names) {
  QStringList list;
  for (const std::string& name : names) list.append(QString::fromStdString(name));
  return list.join(QStringLiteral(", "));
}

// A table cell: a '|' would end it.
QString Cell(QString text) { return text.replace(QLatin1Char('|'), QStringLiteral("\\|")); }

}  // namespace

QString FigureListText() {
  QString text;
  for (const bps::FigureSpec& spec : bps::FigureCatalog()) {
    const QString source =
        spec.group.empty()
            ? Tr("presets %1").arg(Joined(spec.presets))
            : Tr("group %1").arg(QString::fromStdString(spec.group));
    text += QStringLiteral("%1  %2  %3  (%4; %5)\n")
                .arg(QString::fromStdString(spec.id), -14)
                .arg(QString::fromStdString(spec.numbers), -10)
                .arg(QCoreApplication::translate("FigureCatalog", spec.title.c_str()), source,
                     Tr("%1 run(s)").arg(spec.runs));
  }
  text += Tr("Not made:") + QLatin1Char('\n');
  for (const QString& line : FigureWindow::UnmadeLines()) text += QStringLiteral("  ") + line + '\n';
  return text;
}

QString GalleryMarkdown() {
  // English on purpose (README is), see the header.
  QString text = QStringLiteral(
      "| Thesis figure | Our figure | Command | Note |\n"
      "|---|---|---|---|\n");
  for (const bps::FigureSpec& spec : bps::FigureCatalog()) {
    const QString id = QString::fromStdString(spec.id);
    const QString numbers = QString::fromStdString(spec.numbers);
    QString note = spec.group.empty()
                       ? (spec.presets.size() == 1 ? QStringLiteral("Preset %1")
                                                   : QStringLiteral("Presets %1"))
                             .arg(Joined(spec.presets))
                       : QStringLiteral("Group `%1`").arg(QString::fromStdString(spec.group));
    note += QStringLiteral("; %1 run%2 per algorithm by default.")
                .arg(spec.runs)
                .arg(spec.runs == 1 ? QString() : QStringLiteral("s"));
    if (!spec.note.empty()) note += QLatin1Char(' ') + QString::fromStdString(spec.note);
    // A thumbnail that links to the full picture: a table of 33 full-width images would be
    // a long scroll.
    text += QStringLiteral("| %1 | [<img src=\"resources/gallery/%3.png\" width=\"320\" "
                           "alt=\"Fig. %2\">](resources/gallery/%3.png) | "
                           "`bps-workbench --figure %2 --export figures` | %4 |\n")
                .arg(Cell(QStringLiteral("**%1** %2")
                              .arg(numbers, QString::fromStdString(spec.title))),
                     numbers, id, Cell(note));
  }
  text += QStringLiteral("\nNot made, with why:\n\n");
  for (const bps::UnmadeFigure& figure : bps::UnmadeFigures()) {
    text += QStringLiteral("- Fig. %1: %2.\n")
                .arg(QString::fromStdString(figure.numbers), QString::fromStdString(figure.reason));
  }
  return text;
}

}  // namespace bps::workbench
