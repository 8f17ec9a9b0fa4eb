// bps-workbench: the Qt desktop application. See workbench_options.h for the command line.
#include <cstdio>

#include <QApplication>
#include <QTimer>
#include <QIcon>

#include "compare_window.h"
#include "estop_benchmark.h"
#include "figure_list.h"
#include "figure_window.h"
#include "hardware_dock.h"
#include "language.h"
#include "link/host/tuning_session.h"
#include "main_window.h"
#include "results_view.h"
#include "scripted_figure.h"
#include "scripted_run.h"
#include "workbench_benchmark.h"
#include "workbench_info.h"
#include "workbench_options.h"

namespace {

// --language must be known before any string is translated, so it is read before the parser.
QString RequestedLanguage(const QStringList& arguments) {
  for (int i = 0; i + 1 < arguments.size(); ++i) {
    if (arguments[i] == QLatin1String("--language")) return arguments[i + 1];
  }
  for (const QString& argument : arguments) {
    if (argument.startsWith(QLatin1String("--language="))) return argument.mid(11);
  }
  return QString();
}

// --list-figures and --figure with --export open no window: without a -platform they run
// offscreen, so that they work over ssh and in CI with no display.
bool Headless(int argc, char** argv) {
  bool figure = false;
  bool exports = false;
  bool list = false;
  for (int i = 1; i < argc; ++i) {
    const QByteArray argument(argv[i]);
    if (argument == "-platform" || argument.startsWith("-platform=")) return false;
    figure = figure || argument == "--figure" || argument.startsWith("--figure=");
    exports = exports || argument == "--export" || argument.startsWith("--export=");
    list = list || argument == "--list-figures";
  }
  return (list || (figure && exports)) && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM");
}

}  // namespace

int main(int argc, char** argv) {
  if (Headless(argc, argv)) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication application(argc, argv);
  QCoreApplication::setOrganizationName(bps::workbench::kOrganisationName);
  QCoreApplication::setApplicationName(bps::workbench::kApplicationName);
  QCoreApplication::setApplicationVersion(QStringLiteral(BPS_VERSION));
  QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/bps-workbench.svg")));

  const QStringList arguments = QCoreApplication::arguments();
  bps::workbench::InstallTranslations(
      application, bps::workbench::ResolveLanguage(RequestedLanguage(arguments)));

  const bps::workbench::ParsedOptions parsed = bps::workbench::ParseWorkbenchOptions(arguments);
  if (!parsed.options) {
    std::fprintf(parsed.exit_code == 0 ? stdout : stderr, "%s\n", qPrintable(parsed.message));
    return parsed.exit_code;
  }
  const bps::workbench::WorkbenchOptions& options = *parsed.options;
  if (options.list_figures) {
    const QString text = options.markdown ? bps::workbench::GalleryMarkdown()
                                          : bps::workbench::FigureListText();
    std::fputs(text.toUtf8().constData(), stdout);
    return 0;
  }
  if (!options.figures.isEmpty() && !options.export_directory.isEmpty()) {
    // ExportFigure renders through a hidden window; its closing must not end the loop.
    QApplication::setQuitOnLastWindowClosed(false);
    bps::workbench::ScriptedFigure script(options);
    script.Begin();
    return application.exec();
  }

  bps::workbench::MainWindow window;
  if (!options.preset.isEmpty()) window.LoadPreset(options.preset);
  if (!options.experiment_file.isEmpty() &&
      !window.OpenExperimentFile(options.experiment_file, options.quit_when_done)) {
    if (options.quit_when_done) {
      std::fprintf(stderr, "bps-workbench: error: %s\n", qPrintable(window.last_open_error()));
      return 1;
    }
  }
  window.show();

  if (options.estop_benchmark) {
    bps::workbench::EStopBenchmark::Options estop;
    estop.trials = options.estop_trials;
    estop.link = options.link;
    estop.emulator = options.emulator;
    estop.keep_open = options.keep_open;
    bps::workbench::EStopBenchmark benchmark(window, estop);
    benchmark.Begin();
    return application.exec();
  }
  if (!options.link.isEmpty()) {
    window.hardware()->SetAddressText(options.link);
    window.hardware()->ConnectLink();
  }
  QTimer tune_when_connected;
  if (!options.tune_directory.isEmpty()) {
    tune_when_connected.setInterval(100);
    QObject::connect(&tune_when_connected, &QTimer::timeout, [&] {
      if (!window.hardware()->connected()) return;
      tune_when_connected.stop();
      const bool resume =
          bps::link::TuningSession::HasCheckpoint(options.tune_directory.toStdString());
      QString error;
      if (!window.StartHardwareSession(options.tune_directory, resume, &error)) {
        std::fprintf(stderr, "bps-workbench: %s\n", qPrintable(error));
      }
    });
    tune_when_connected.start();
  }
  if (options.benchmark) {
    bps::workbench::WorkbenchBenchmark benchmark(window, options.benchmark_iterations);
    benchmark.Begin();
    return application.exec();
  }
  if (!options.figures.isEmpty()) {  // one figure, in the Figures window
    window.ShowFigure(options.figures.front());
    bps::workbench::FigureWindow* figures = window.figure_window();
    if (options.runs) figures->SetRuns(*options.runs);
    figures->SetFraction(options.fraction);
    figures->Make();
    return application.exec();
  }
  bps::workbench::ScriptedRun script(window, options);
  if (options.start && !script.Begin() && options.quit_when_done) return 1;
  if (!options.view.isEmpty()) window.results()->ShowPage(options.view);
  if (!options.compare_group.isEmpty()) {
    bps::workbench::CompareWindow* compare = window.compare_window();
    compare->SelectGroup(options.compare_group);
    compare->SetRuns(options.compare_runs);
    if (options.iterations) compare->SetIterations(*options.iterations);
    compare->show();
    compare->StartComparison();
  }
  return application.exec();
}
