// The thesis figures in the workbench (issue 14), driven as a user drives them (offscreen):
// the Figures window makes a figure with a tiny fraction, its panels appear, the export
// writes the four files and the CSV holds the numbers of the same FigureRun made here; Stop
// ends a figure; the Figures menu has one action per catalogue entry and lists the unmade
// ones; the Compare window's Figures button lists its group's figures and opens the window
// with its runs and fraction. Headless: `bps-workbench --figure` writes valid PNG, SVG, PDF
// and the run's CSV for figures of four different parts, its convergence bands equal `bps
// compare`'s curves, it refuses bad options with exit code 2 and a failed export with 1; `--list-figures` lists every entry, `--markdown` the gallery.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QMenu>
#include <QMap>
#include <QMenuBar>
#include <QProgressBar>
#include <QPushButton>
#include <QSet>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QToolButton>
#include <QXmlStreamReader>
#include <QtTest>

#include "compare_window.h"
#include "figure_window.h"
#include "figures/entry_labels.h"
#include "figures/figure_catalog.h"
#include "figures/figure_run.h"
#include "figures/figure_view.h"
#include "main_window.h"
#include "support/cli_files.h"
#include "support/cli_runner.h"

using bps::workbench::CompareWindow;
using bps::workbench::FigureWindow;
using bps::workbench::MainWindow;

namespace {

constexpr int kTimeoutMs = 300000;  // generous: CI machines are shared and slow
// The quick-look fraction of the tests: every preset still runs at least one iteration
// (FigureRun keeps one), so every part has data, in seconds.
constexpr double kTinyFraction = 0.01;

QByteArray ReadAll(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  return file.readAll();
}

bool IsSvg(const QString& path) {
  const QByteArray text = ReadAll(path);
  QXmlStreamReader xml(text);
  bool saw_svg = false;
  while (!xml.atEnd()) {
    xml.readNext();
    if (xml.isStartElement() && xml.name() == QLatin1String("svg")) saw_svg = true;
  }
  return saw_svg && !xml.hasError();
}

// The figure `id` made here, in this process, from the same options: its CSV as
// WriteFigureCsv writes it (the numbers the exported CSV must hold).
QByteArray ExpectedCsv(const std::string& id, const bps::FigureOptions& options) {
  const bps::FigureSpec* spec = bps::FindFigure(id);
  if (spec == nullptr) return {};
  bps::FigureRun run(*spec, options);
  while (!run.done()) run.Step();
  const bps::FigureData figure = run.Build();
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::tmpfile(), &std::fclose);
  bps::WriteFigureCsv(file.get(), figure);
  std::fflush(file.get());
  std::rewind(file.get());
  QByteArray text;
  char buffer[65536];
  std::size_t read = 0;
  while ((read = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
    text.append(buffer, static_cast<qsizetype>(read));
  }
  return text;
}

// The four files of `id` in `directory`: a PNG QImage loads, an SVG with an <svg> element,
// a PDF, a CSV with more than its header. "" when they are, else what is wrong.
QString FilesProblem(const QString& directory, const QString& id) {
  const QDir dir(directory);
  const QImage image(dir.filePath(id + QStringLiteral(".png")));
  if (image.isNull() || image.width() < 100 || image.height() < 100) {
    return id + QStringLiteral(".png does not load as an image of a figure");
  }
  if (!IsSvg(dir.filePath(id + QStringLiteral(".svg")))) return id + QStringLiteral(".svg");
  if (!ReadAll(dir.filePath(id + QStringLiteral(".pdf"))).startsWith("%PDF-")) {
    return id + QStringLiteral(".pdf");
  }
  if (ReadAll(dir.filePath(id + QStringLiteral(".csv"))).count('\n') < 2) {
    return id + QStringLiteral(".csv has no rows");
  }
  return QString();
}

QStringList MenuIds(const QMenu* menu) {
  QStringList ids;
  for (const QAction* action : menu->actions()) {
    if (!action->data().toString().isEmpty()) ids.append(action->data().toString());
  }
  return ids;
}

bps::testing::CliResult RunWorkbench(const QStringList& arguments) {
  return bps::testing::RunCli(QStringLiteral(BPS_WORKBENCH_PATH), QDir::tempPath(),
                              QStringList{QStringLiteral("-platform"), QStringLiteral("offscreen")} +
                                  arguments,
                              kTimeoutMs);
}

}  // namespace

class FigureWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);  // settings go to a test location
    QCoreApplication::setOrganizationName(QStringLiteral("bps-test"));
  }

  void MakeShowsThePanelsAndExportsTheRunsNumbers() {
    FigureWindow window;
    window.show();
    QVERIFY(!window.export_button()->isEnabled());  // nothing to export yet
    QString error;
    QTemporaryDir directory;
    QVERIFY(!window.ExportTo(directory.path(), &error));
    QVERIFY2(error.contains(QStringLiteral("Make")), qPrintable(error));

    // Picked in the combo as a user would: Fig. 5.13, a test run of each algorithm.
    const int index = window.figure_box()->findData(QStringLiteral("fig-5.13"));
    QVERIFY(index >= 0);
    window.figure_box()->setCurrentIndex(index);
    QVERIFY(window.figure_box()->currentText().startsWith(QStringLiteral("Fig. 5.13 – ")));
    QCOMPARE(window.runs(), bps::FindFigure("5.13")->runs);  // the figure's default
    window.SetFraction(kTinyFraction);
    QCOMPARE(window.fraction(), kTinyFraction);  // the "1/100" choice
    QSignalSpy finished(&window, &FigureWindow::figureFinished);
    QTest::mouseClick(window.make_button(), Qt::LeftButton);
    QVERIFY(window.running() || finished.count() == 1);
    QVERIFY(finished.count() == 1 || finished.wait(kTimeoutMs));
    QCOMPARE(finished.first().at(0).toBool(), true);
    QCOMPARE(window.progress_bar()->value(), window.progress_bar()->maximum());
    QVERIFY(window.status_label()->text().contains(QStringLiteral("5.13")));
    QVERIFY(!window.figure().panels.empty());
    QCOMPARE(window.view()->panel_count(), static_cast<int>(window.figure().panels.size()));
    QVERIFY(window.export_button()->isEnabled());

    QVERIFY2(window.ExportTo(directory.path(), &error), qPrintable(error));
    const QString problem = FilesProblem(directory.path(), QStringLiteral("fig-5.13"));
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    bps::FigureOptions options;
    options.runs = bps::FindFigure("5.13")->runs;
    options.iteration_fraction = kTinyFraction;
    QCOMPARE(ReadAll(QDir(directory.path()).filePath(QStringLiteral("fig-5.13.csv"))),
             ExpectedCsv("fig-5.13", options));
  }

  void FractionAndFigureSelection() {
    FigureWindow window;
    QVERIFY(window.SelectFigure(QStringLiteral("5.27")));  // inside 5.26-5.27
    QCOMPARE(window.selected_id(), QStringLiteral("fig-5.26-5.27"));
    QVERIFY(window.SelectFigure(QStringLiteral("fig-5.8")));
    QCOMPARE(window.runs(), 5);  // the thesis' runs for its sd bands
    QVERIFY(!window.SelectFigure(QStringLiteral("5.19")));  // a drawing: not made
    QVERIFY(!window.SelectFigure(QStringLiteral("no-such-figure")));
    QCOMPARE(window.selected_id(), QStringLiteral("fig-5.8"));  // kept
    QCOMPARE(window.fraction(), 1.0);  // the default: the thesis' full runs
    window.SetFraction(0.1);
    QCOMPARE(window.fraction(), 0.1);
    window.SetFraction(0.25);  // not one of the choices: added
    QCOMPARE(window.fraction(), 0.25);
    window.SetFraction(1.0);
    QCOMPARE(window.fraction(), 1.0);
    QVERIFY(window.figure_box()->toolTip().contains(QStringLiteral("5.19")));  // why not
  }

  void StopEndsAFigure() {
    FigureWindow window;
    QVERIFY(window.SelectFigure(QStringLiteral("5.14")));  // N = 100 particles: minutes in full
    QSignalSpy finished(&window, &FigureWindow::figureFinished);
    QVERIFY(window.Make());
    QVERIFY(window.running());
    window.StopMaking();
    QVERIFY(finished.wait(kTimeoutMs));
    QCOMPARE(finished.first().at(0).toBool(), false);
    QVERIFY(!window.running());
    QVERIFY(window.make_button()->isEnabled());
    QVERIFY(window.figure().panels.empty());  // nothing half made is shown
  }

  void TheFiguresMenuHasOneActionPerEntry() {
    MainWindow window;
    QMenu* menu = window.figures_menu();
    QVERIFY(menu != nullptr);
    QVERIFY(window.menuBar()->actions().contains(menu->menuAction()));
    QStringList expected;
    for (const bps::FigureSpec& spec : bps::FigureCatalog()) {
      expected.append(QString::fromStdString(spec.id));
    }
    QCOMPARE(MenuIds(menu), expected);
    QMenu* unmade = nullptr;
    for (QAction* action : menu->actions()) {
      if (action->menu() != nullptr) unmade = action->menu();
    }
    QVERIFY(unmade != nullptr);
    QCOMPARE(unmade->actions().size(), static_cast<int>(bps::UnmadeFigures().size()));
    for (const QAction* action : unmade->actions()) {
      QVERIFY(!action->isEnabled());
      QVERIFY(action->text().contains(QStringLiteral("not made: ")));
    }
    // An entry opens the window on its figure.
    for (QAction* action : menu->actions()) {
      if (action->data().toString() == QLatin1String("fig-5.28")) action->trigger();
    }
    QVERIFY(window.figure_window()->isVisible());
    QCOMPARE(window.figure_window()->selected_id(), QStringLiteral("fig-5.28"));
  }

  void TheCompareWindowListsItsGroupsFigures() {
    MainWindow window;
    CompareWindow* compare = window.compare_window();
    for (const char* group : {"thesis-5.2-interval", "thesis-5.3", "thesis-5.2-particles"}) {
      QVERIFY(compare->SelectGroup(QString::fromLatin1(group)));
      QStringList expected;
      for (const bps::FigureSpec* spec : bps::FiguresOfGroup(group)) {
        expected.append(QString::fromStdString(spec->id));
      }
      QVERIFY(!expected.isEmpty());
      QCOMPARE(MenuIds(compare->figures_button()->menu()), expected);
      QVERIFY(compare->figures_button()->isEnabled());
    }
    QVERIFY(compare->SelectGroup(QStringLiteral("thesis-5.2-interval")));
    QCOMPARE(compare->IterationFraction(), 1.0);  // "as in the preset"
    compare->SetRuns(2);
    compare->SetIterations(1);
    const double fraction = compare->IterationFraction();
    QVERIFY(fraction > 0.0 && fraction < 1.0);
    QSignalSpy requested(compare, &CompareWindow::figureRequested);
    for (QAction* action : compare->figures_button()->menu()->actions()) {
      if (action->data().toString() == QLatin1String("fig-5.8")) action->trigger();
    }
    QCOMPARE(requested.count(), 1);
    QCOMPARE(requested.first().at(0).toString(), QStringLiteral("fig-5.8"));
    QCOMPARE(window.figure_window()->selected_id(), QStringLiteral("fig-5.8"));
    QCOMPARE(window.figure_window()->runs(), 2);
    QCOMPARE(window.figure_window()->fraction(), fraction);
  }

  void HeadlessFiguresAreValidFilesWithTheRunsNumbers() {
    // Four parts: convergence bands (5.8), test runs (5.13), paths (5.28), scatter (5.32).
    QTemporaryDir directory;
    const bps::testing::CliResult result = RunWorkbench(
        {"--figure", "5.8,5.13,5.28,5.32", "--runs", "2", "--fraction", "0.01", "--png-scale",
         "1", "--export", directory.path()});
    QVERIFY2(result.exit_code == 0, qPrintable(result.err));
    QVERIFY2(result.err.contains(QStringLiteral("4 figure(s) made")), qPrintable(result.err));
    bps::FigureOptions options;
    options.runs = 2;
    options.iteration_fraction = 0.01;
    for (const char* id : {"fig-5.8", "fig-5.13", "fig-5.28", "fig-5.32"}) {
      const QString problem = FilesProblem(directory.path(), QString::fromLatin1(id));
      QVERIFY2(problem.isEmpty(), qPrintable(problem));
      QVERIFY2(result.err.contains(QString::fromLatin1(id) + QStringLiteral(": made in")), id);
      QVERIFY2(ReadAll(QDir(directory.path()).filePath(QString::fromLatin1(id) + ".csv")) ==
                   ExpectedCsv(id, options),
               id);
    }
    // PNG scale 1 is the figure's base size: one panel of 5.32 about 480 x 320 plus title.
    const QImage scatter(QDir(directory.path()).filePath(QStringLiteral("fig-5.32.png")));
    QCOMPARE(scatter.size(), bps::widgets::FigureView::ExportSize(1, 1));
  }

  void HeadlessConvergenceBandsEqualBpsCompare() {
    // Fig. 5.8 from `bps-workbench --figure` against `bps compare`'s curves.csv, two programs
    // sharing only the core's comparison. At 0.001 of the iterations the PMMH preset runs 50
    // of its 50,000 and the gradient presets 1 of their 500 (FigureRun rounds, at least 1):
    // `bps compare --iterations 50` then has the same PMMH runs, `--iterations 1` the same
    // gradient runs. Every point of a band is (rollouts, mean, mean - sd, mean + sd).
    QTemporaryDir directory;
    const QDir dir(directory.path());
    bps::testing::CliResult result = RunWorkbench({"--figure", "5.8", "--runs", "2", "--fraction",
                                                   "0.001", "--export", directory.path()});
    QVERIFY2(result.exit_code == 0, qPrintable(result.err));
    struct Point {
      double mean = 0.0;
      double sd = 0.0;
    };
    QMap<QString, Point> expected;  // "legend label@rollouts"
    // The figure names its presets by their legend labels (figures/entry_labels.h).
    QMap<QString, QString> label_of;  // preset -> label
    {
      const bps::FigureRun plan_only(*bps::FindFigure("5.8"), bps::FigureOptions{});
      const std::vector<std::string> labels = bps::EntryLabels(plan_only.plan());
      for (std::size_t e = 0; e < labels.size(); ++e) {
        label_of.insert(QString::fromStdString(plan_only.plan().entries[e].name),
                        QString::fromStdString(labels[e]));
      }
    }
    for (const char* iterations : {"1", "50"}) {
      const QString out = dir.filePath(QStringLiteral("compare_") + iterations);
      result = bps::testing::RunCli(
          QStringLiteral(BPS_CLI_PATH), directory.path(),
          {"compare", "thesis-5.2-interval", "--runs", "2", "--iterations", iterations, "--quiet",
           "--out", out},
          kTimeoutMs);
      QVERIFY2(result.exit_code == 0, qPrintable(result.err));
      // preset,algorithm,quantity,iteration,rollouts,mean,sd,runs
      const QStringList lines = bps::testing::ReadLines(out + QStringLiteral("/curves.csv"));
      QVERIFY(lines.size() > 1);
      for (const QString& line : lines.mid(1)) {
        const QStringList fields = line.split(QLatin1Char(','));
        QCOMPARE(fields.size(), 8);
        const bool pmmh = fields[1] == QLatin1String("pmmh");
        if (pmmh != (QLatin1String(iterations) == QLatin1String("50"))) continue;
        // The group also holds this project's tempered SMC preset (issue 13), which the
        // thesis figure leaves out; every other entry is the figure's.
        if (fields[1] == QLatin1String("smc_tempered")) {
          QVERIFY(!label_of.contains(fields[0]));
          continue;
        }
        QVERIFY2(label_of.contains(fields[0]), qPrintable(fields[0]));
        expected.insert(label_of.value(fields[0]) + QLatin1Char('@') + fields[4],
                        {fields[5].toDouble(), fields[6].toDouble()});
      }
    }
    // panel,panel_title,series,style,x_quantity,x_unit,x,y_quantity,y_unit,y,low,high (no
    // field of this figure holds a comma, so a plain split reads it)
    const QStringList lines = bps::testing::ReadLines(dir.filePath(QStringLiteral("fig-5.8.csv")));
    QVERIFY(lines.size() > 1);
    QSet<QString> seen;
    for (const QString& line : lines.mid(1)) {
      const QStringList fields = line.split(QLatin1Char(','));
      QCOMPARE(fields.size(), 12);
      QCOMPARE(fields[3], QStringLiteral("band"));
      const QString key = fields[2] + QLatin1Char('@') + fields[6];
      QVERIFY2(expected.contains(key), qPrintable(key));
      const Point point = expected.value(key);
      // The same runs' doubles: only mean -/+ sd is computed on each side, so a rounding of
      // the last bit is all that may differ.
      const double tolerance = 1e-12 * std::max(1.0, std::abs(point.mean) + point.sd);
      QVERIFY2(std::abs(fields[9].toDouble() - point.mean) <= tolerance, qPrintable(line));
      QVERIFY2(std::abs(fields[10].toDouble() - (point.mean - point.sd)) <= tolerance,
               qPrintable(line));
      QVERIFY2(std::abs(fields[11].toDouble() - (point.mean + point.sd)) <= tolerance,
               qPrintable(line));
      seen.insert(key);
    }
    QCOMPARE(seen.size(), static_cast<int>(expected.size()));  // every point of every curve
  }

  void HeadlessRefusalsAndFailures() {
    bps::testing::CliResult result =
        RunWorkbench({"--figure", "5.99", "--export", QDir::tempPath()});
    QCOMPARE(result.exit_code, 2);
    QVERIFY2(result.err.contains(QStringLiteral("5.99")), qPrintable(result.err));
    result = RunWorkbench({"--figure", "5.8", "--fraction", "2", "--export", QDir::tempPath()});
    QCOMPARE(result.exit_code, 2);
    QVERIFY2(result.err.contains(QStringLiteral("--fraction")), qPrintable(result.err));
    result = RunWorkbench({"--figure", "5.8", "--runs", "0", "--export", QDir::tempPath()});
    QCOMPARE(result.exit_code, 2);
    // A folder that cannot be made (its parent is a file): the figure is made, the export
    // fails, exit code 1 naming it.
    QTemporaryDir directory;
    QFile blocker(QDir(directory.path()).filePath(QStringLiteral("blocker")));
    QVERIFY(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    result = RunWorkbench({"--figure", "5.32", "--fraction", "0.01", "--export",
                           blocker.fileName() + QStringLiteral("/out")});
    QCOMPARE(result.exit_code, 1);
    QVERIFY2(result.err.contains(QStringLiteral("error: fig-5.32")), qPrintable(result.err));
  }

  void ListFiguresNamesEveryEntry() {
    bps::testing::CliResult result = RunWorkbench({"--list-figures"});
    QCOMPARE(result.exit_code, 0);
    const QStringList lines = result.out.split(QLatin1Char('\n'));
    for (const bps::FigureSpec& spec : bps::FigureCatalog()) {
      bool found = false;
      for (const QString& line : lines) {
        found = found || (line.startsWith(QString::fromStdString(spec.id) + QLatin1Char(' ')) &&
                          line.contains(QString::fromStdString(spec.title)));
      }
      QVERIFY2(found, spec.id.c_str());
    }
    for (const bps::UnmadeFigure& figure : bps::UnmadeFigures()) {
      QVERIFY2(result.out.contains(QString::fromStdString(figure.reason)), figure.numbers.c_str());
    }

    result = RunWorkbench({"--list-figures", "--markdown"});
    QCOMPARE(result.exit_code, 0);
    QVERIFY(result.out.startsWith(QStringLiteral("| Thesis figure |")));
    for (const bps::FigureSpec& spec : bps::FigureCatalog()) {
      const QString picture = QStringLiteral("](resources/gallery/%1.png)")
                                  .arg(QString::fromStdString(spec.id));
      QCOMPARE(result.out.count(picture), 1);
      QVERIFY(result.out.contains(QStringLiteral("`bps-workbench --figure %1 --export figures`")
                                      .arg(QString::fromStdString(spec.numbers))));
    }
    for (const bps::UnmadeFigure& figure : bps::UnmadeFigures()) {
      QVERIFY(result.out.contains(QStringLiteral("- Fig. %1: ")
                                      .arg(QString::fromStdString(figure.numbers))));
    }
  }
};

QTEST_MAIN(FigureWindowTest)
#include "figure_window_test.moc"
