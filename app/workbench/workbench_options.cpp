#include "workbench_options.h"

#include <algorithm>
#include <string>
#include <vector>

#include <QCommandLineParser>
#include <QCoreApplication>

#include "experiment/presets/presets.h"
#include "figures/figure_catalog.h"
#include "link/transport/link_address.h"

namespace bps::workbench {
namespace {

bool IsPreset(const QString& name) { return bps::PresetJson(name.toStdString()).has_value(); }

}  // namespace

ParsedOptions ParseWorkbenchOptions(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(QCoreApplication::translate(
      "WorkbenchOptions", "Bayesian policy search workbench: learn controller gains by MCMC."));
  const QCommandLineOption help = parser.addHelpOption();
  const QCommandLineOption version = parser.addVersionOption();
  const QCommandLineOption preset(
      QStringLiteral("preset"),
      QCoreApplication::translate("WorkbenchOptions", "Open the preset <name>."),
      QStringLiteral("name"));
  const QCommandLineOption iterations(
      QStringLiteral("iterations"),
      QCoreApplication::translate("WorkbenchOptions", "Run <k> iterations instead of the preset's."),
      QStringLiteral("k"));
  const QCommandLineOption export_directory(
      QStringLiteral("export"),
      QCoreApplication::translate("WorkbenchOptions",
                                  "When the run ends, write all plots and CSV files to <dir>."),
      QStringLiteral("dir"));
  const QCommandLineOption start(
      QStringLiteral("start"),
      QCoreApplication::translate("WorkbenchOptions", "Start the run at once."));
  const QCommandLineOption quit(
      QStringLiteral("quit-when-done"),
      QCoreApplication::translate("WorkbenchOptions", "Exit when the run (and export) is done."));
  const QCommandLineOption benchmark(
      QStringLiteral("benchmark"),
      QCoreApplication::translate(
          "WorkbenchOptions",
          "Measure event-loop latency, plot refresh rate and run speed, print them and exit."));
  const QCommandLineOption language(
      QStringLiteral("language"),
      QCoreApplication::translate("WorkbenchOptions", "User-interface language (en, tr)."),
      QStringLiteral("code"));
  const QCommandLineOption view(
      QStringLiteral("view"),
      QCoreApplication::translate("WorkbenchOptions",
                                  "Show the results tab <name> (traces, histograms, return, "
                                  "acceptance, adaptation, time, path, animation, diagnostics, "
                                  "autocorrelation, stages)."),
      QStringLiteral("name"));
  const QCommandLineOption compare(
      QStringLiteral("compare"),
      QCoreApplication::translate("WorkbenchOptions",
                                  "Open the Compare window on the preset group <group> and start."),
      QStringLiteral("group"));
  const QCommandLineOption runs(
      QStringLiteral("runs"),
      QCoreApplication::translate("WorkbenchOptions",
                                  "Runs per algorithm for --compare and --figure."),
      QStringLiteral("k"));
  const QCommandLineOption link(
      QStringLiteral("link"),
      QCoreApplication::translate("WorkbenchOptions",
                                  "Connect the Hardware dock to <link> (udp://HOST:PORT or "
                                  "serial:PATH?baud=B)."),
      QStringLiteral("link"));
  const QCommandLineOption estop_benchmark(
      QStringLiteral("estop-benchmark"),
      QCoreApplication::translate("WorkbenchOptions",
                                  "Measure the emergency stop from the key press to the device's "
                                  "acknowledged zero torque against the emulator, print and exit."));
  const QCommandLineOption trials(
      QStringLiteral("trials"),
      QCoreApplication::translate("WorkbenchOptions", "E-stop presses for --estop-benchmark."),
      QStringLiteral("n"));
  const QCommandLineOption emulator(
      QStringLiteral("emulator"),
      QCoreApplication::translate("WorkbenchOptions",
                                  "The bps-pantograph-emulator to start for --estop-benchmark."),
      QStringLiteral("path"));
  const QCommandLineOption keep_open(
      QStringLiteral("keep-open"),
      QCoreApplication::translate("WorkbenchOptions",
                                  "After --estop-benchmark, keep the window open."));
  const QCommandLineOption tune(
      QStringLiteral("tune"),
      QCoreApplication::translate("WorkbenchOptions",
                                  "With --link: once connected, tune the experiment on the device, "
                                  "checkpointed into <dir> (resumed if <dir> holds a checkpoint)."),
      QStringLiteral("dir"));
  const QCommandLineOption figure(
      QStringLiteral("figure"),
      QCoreApplication::translate("WorkbenchOptions",
                                  "Make the thesis figure <id> (fig-5.8, 5.8, a list 5.8,5.9 or "
                                  "all) headless and write ID.png, .svg, .pdf and .csv to the "
                                  "--export folder; without --export, open the Figures window "
                                  "on one figure and make it."),
      QStringLiteral("id"));
  const QCommandLineOption fraction(
      QStringLiteral("fraction"),
      QCoreApplication::translate("WorkbenchOptions",
                                  "For --figure: run this fraction <f> in (0, 1] of every "
                                  "preset's iterations (equal load kept)."),
      QStringLiteral("f"));
  const QCommandLineOption png_scale(
      QStringLiteral("png-scale"),
      QCoreApplication::translate("WorkbenchOptions",
                                  "For --figure: the PNG's size as a multiple <s> in (0, 8] of "
                                  "the figure's base size."),
      QStringLiteral("s"));
  const QCommandLineOption list_figures(
      QStringLiteral("list-figures"),
      QCoreApplication::translate("WorkbenchOptions",
                                  "Print the thesis figures that can be made, and those that "
                                  "cannot with why, and exit."));
  const QCommandLineOption markdown(
      QStringLiteral("markdown"),
      QCoreApplication::translate("WorkbenchOptions",
                                  "With --list-figures: print README's gallery section."));
  parser.addOptions({preset, iterations, export_directory, start, quit, benchmark, language, view,
                     compare, runs, link, estop_benchmark, trials, emulator, keep_open, tune,
                     figure, fraction, png_scale, list_figures, markdown});
  parser.addPositionalArgument(
      QStringLiteral("file"),
      QCoreApplication::translate("WorkbenchOptions", "An experiment file to open."),
      QStringLiteral("[file]"));

  ParsedOptions parsed;
  if (!parser.parse(arguments)) {
    parsed.message = parser.errorText();
    parsed.exit_code = 2;
    return parsed;
  }
  if (parser.isSet(help)) {
    parsed.message = parser.helpText();
    return parsed;
  }
  if (parser.isSet(version)) {
    parsed.message = QCoreApplication::applicationName() + QLatin1Char(' ') +
                     QCoreApplication::applicationVersion();
    return parsed;
  }
  WorkbenchOptions options;
  auto fail = [&parsed](const QString& message) {
    parsed.message = message;
    parsed.exit_code = 2;
    return parsed;
  };
  if (parser.isSet(preset)) {
    options.preset = parser.value(preset);
    if (!IsPreset(options.preset)) {
      return fail(QCoreApplication::translate("WorkbenchOptions",
                                              "--preset: unknown preset '%1' (bps presets lists them)")
                      .arg(options.preset));
    }
  }
  const QStringList positional = parser.positionalArguments();
  if (positional.size() > 1) {
    return fail(QCoreApplication::translate("WorkbenchOptions", "expected at most one file, got %1")
                    .arg(positional.size()));
  }
  if (!positional.isEmpty()) {
    if (!options.preset.isEmpty()) {
      return fail(QCoreApplication::translate("WorkbenchOptions",
                                              "give either --preset or a file, not both"));
    }
    options.experiment_file = positional.front();
  }
  if (parser.isSet(iterations)) {
    bool ok = false;
    const int value = parser.value(iterations).toInt(&ok);
    if (!ok || value < 1) {
      return fail(QCoreApplication::translate("WorkbenchOptions",
                                              "--iterations: expected an integer >= 1, got '%1'")
                      .arg(parser.value(iterations)));
    }
    options.iterations = value;
    options.benchmark_iterations = value;
  }
  options.export_directory = parser.value(export_directory);
  options.quit_when_done = parser.isSet(quit);
  options.start = parser.isSet(start) || options.quit_when_done || !options.export_directory.isEmpty();
  options.benchmark = parser.isSet(benchmark);
  if (parser.isSet(language)) {
    options.language = parser.value(language);
    if (options.language != QLatin1String("en") && options.language != QLatin1String("tr")) {
      return fail(QCoreApplication::translate("WorkbenchOptions",
                                              "--language: expected en or tr, got '%1'")
                      .arg(options.language));
    }
  }
  options.view = parser.value(view);
  static const QStringList kViews = {"traces", "histograms", "return", "acceptance",
                                     "adaptation", "time", "path", "animation",
                                     "diagnostics", "autocorrelation", "stages"};
  if (!options.view.isEmpty() && !kViews.contains(options.view)) {
    return fail(QCoreApplication::translate("WorkbenchOptions", "--view: expected one of %1, got '%2'")
                    .arg(kViews.join(QStringLiteral(", ")), options.view));
  }
  options.compare_group = parser.value(compare);
  if (!options.compare_group.isEmpty()) {
    const std::vector<std::string> groups = bps::PresetGroups();
    if (std::find(groups.begin(), groups.end(), options.compare_group.toStdString()) ==
        groups.end()) {
      return fail(QCoreApplication::translate("WorkbenchOptions",
                                              "--compare: unknown group '%1' (bps compare --list)")
                      .arg(options.compare_group));
    }
  }
  if (parser.isSet(runs)) {
    bool ok = false;
    options.compare_runs = parser.value(runs).toInt(&ok);
    if (!ok || options.compare_runs < 1 || options.compare_runs > 100) {
      return fail(QCoreApplication::translate("WorkbenchOptions",
                                              "--runs: expected an integer from 1 to 100, got '%1'")
                      .arg(parser.value(runs)));
    }
    options.runs = options.compare_runs;
  }
  if (parser.isSet(figure)) {
    const QString value = parser.value(figure);
    if (value == QLatin1String("all")) {
      for (const bps::FigureSpec& spec : bps::FigureCatalog()) {
        options.figures.append(QString::fromStdString(spec.id));
      }
    } else {
      for (const QString& name : value.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        const bps::FigureSpec* spec = bps::FindFigure(name.trimmed().toStdString());
        if (spec == nullptr) {
          return fail(QCoreApplication::translate(
                          "WorkbenchOptions",
                          "--figure: unknown figure '%1' (--list-figures lists them)")
                          .arg(name));
        }
        options.figures.append(QString::fromStdString(spec->id));
      }
      if (options.figures.isEmpty()) {
        return fail(QCoreApplication::translate("WorkbenchOptions",
                                                "--figure: expected a figure id, got '%1'")
                        .arg(value));
      }
    }
    if (options.export_directory.isEmpty() && options.figures.size() != 1) {
      return fail(QCoreApplication::translate(
          "WorkbenchOptions",
          "--figure with several figures needs --export DIR (where the files go)"));
    }
  }
  if (parser.isSet(fraction)) {
    bool ok = false;
    options.fraction = parser.value(fraction).toDouble(&ok);
    // Written so that NaN fails too.
    if (!ok || !(options.fraction > 0.0 && options.fraction <= 1.0)) {
      return fail(QCoreApplication::translate("WorkbenchOptions",
                                              "--fraction: expected a number in (0, 1], got '%1'")
                      .arg(parser.value(fraction)));
    }
  }
  if (parser.isSet(png_scale)) {
    bool ok = false;
    options.png_scale = parser.value(png_scale).toDouble(&ok);
    if (!ok || !(options.png_scale > 0.0 && options.png_scale <= 8.0)) {
      return fail(QCoreApplication::translate("WorkbenchOptions",
                                              "--png-scale: expected a number in (0, 8], got '%1'")
                      .arg(parser.value(png_scale)));
    }
  }
  if ((parser.isSet(fraction) || parser.isSet(png_scale)) && options.figures.isEmpty()) {
    return fail(QCoreApplication::translate("WorkbenchOptions",
                                            "--fraction and --png-scale need --figure"));
  }
  options.list_figures = parser.isSet(list_figures);
  options.markdown = parser.isSet(markdown);
  if (options.markdown && !options.list_figures) {
    return fail(QCoreApplication::translate("WorkbenchOptions", "--markdown needs --list-figures"));
  }
  if (options.list_figures && !options.figures.isEmpty()) {
    return fail(QCoreApplication::translate("WorkbenchOptions",
                                            "give either --figure or --list-figures, not both"));
  }
  options.link = parser.value(link);
  if (!options.link.isEmpty()) {
    std::string error;
    if (!bps::link::ParseLinkAddress(options.link.toStdString(), &error)) {
      return fail(QCoreApplication::translate("WorkbenchOptions", "--link: %1")
                      .arg(QString::fromStdString(error)));
    }
  }
  options.estop_benchmark = parser.isSet(estop_benchmark);
  if (parser.isSet(trials)) {
    bool ok = false;
    options.estop_trials = parser.value(trials).toInt(&ok);
    if (!ok || options.estop_trials < 1 || options.estop_trials > 1000) {
      return fail(QCoreApplication::translate("WorkbenchOptions",
                                              "--trials: expected an integer from 1 to 1000, got '%1'")
                      .arg(parser.value(trials)));
    }
  }
  options.emulator = parser.value(emulator);
  options.keep_open = parser.isSet(keep_open);
  options.tune_directory = parser.value(tune);
  if (!options.tune_directory.isEmpty() && options.link.isEmpty()) {
    return fail(QCoreApplication::translate("WorkbenchOptions", "--tune needs --link"));
  }
  parsed.options = options;
  return parsed;
}

}  // namespace bps::workbench
