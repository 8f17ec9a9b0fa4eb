#pragma once
/// The workbench's command line. Without options it opens with the default preset (the cart-pole
/// with the simulated plant). Scripted mode, for demonstrations and tests:
///   bps-workbench --preset NAME --iterations K --export DIR --quit-when-done [-platform offscreen]
/// runs the preset in the live window, writes every plot (PNG, SVG, PDF) and CSV to DIR and exits
/// 0 (1 if the run or the export failed). `--benchmark` measures the GUI while a run goes at full
/// speed and prints the figures (workbench_benchmark.h). `--view NAME` opens a results tab
/// (traces, histograms, diagnostics, autocorrelation, return, acceptance, adaptation, time, path,
/// animation); `--compare GROUP [--runs K]`
/// opens the Compare window on a preset group and starts it (with --iterations if given).
/// `--link LINK` connects the Hardware dock at start (udp://HOST:PORT, serial:PATH?baud=B);
/// `--estop-benchmark [--trials N] [--emulator PATH] [--keep-open]` measures the e-stop from
/// the key press (estop_benchmark.h). `--link LINK --tune DIR` starts the tuning session of
/// the experiment on the device once connected (or resumes the one in DIR).
/// The thesis' figures, headless (scripted_figure.h):
///   bps-workbench --figure ID|NUMBER|all [--runs K] [--fraction F] [--png-scale S] --export DIR
///   bps-workbench --list-figures [--markdown]
/// and, without --export, `--figure ID [--runs K] [--fraction F]` opens the Figures window on
/// one figure and makes it.

#include <optional>

#include <QString>
#include <QStringList>

namespace bps::workbench {

struct WorkbenchOptions {
  QString preset;              ///< preset to open ("" = the default preset)
  QString experiment_file;     ///< an experiment file to open instead (positional argument)
  std::optional<int> iterations;  ///< overrides the algorithm's iteration count
  QString export_directory;    ///< write everything here when the run ends
  bool start = false;          ///< start the run at once (implied by --export, --quit-when-done)
  bool quit_when_done = false;
  bool benchmark = false;
  int benchmark_iterations = 50000;
  QString language;            ///< "en" / "tr" for this session ("" = the stored choice)
  QString view;                ///< results tab to show first (ResultsView::ShowPage names)
  QString compare_group;       ///< open the Compare window on this group and start it
  int compare_runs = 5;        ///< --runs for --compare
  QString link;                ///< --link LINK: connect the Hardware dock at start
  bool estop_benchmark = false;  ///< --estop-benchmark (estop_benchmark.h)
  int estop_trials = 30;       ///< --trials N for --estop-benchmark, 1..1000
  QString emulator;            ///< --emulator PATH for --estop-benchmark
  bool keep_open = false;      ///< --keep-open: the e-stop benchmark leaves the window open
  QString tune_directory;      ///< --tune DIR (with --link): the tuning session, resumed if DIR
                               ///< holds a checkpoint
  /// --figure: the catalogue ids to make (FindFigure's names resolved; "all" is every entry),
  /// written to export_directory (headless), or one id shown in the Figures window when
  /// export_directory is empty; empty when not given.
  QStringList figures;
  std::optional<int> runs;     ///< --runs K when given (--figure: else each figure's own)
  double fraction = 1.0;       ///< --fraction F in (0, 1]: FigureOptions::iteration_fraction
  double png_scale = -1.0;     ///< --png-scale S in (0, 8]; < 0: ExportFigure's default
  bool list_figures = false;   ///< --list-figures: print the catalogue and exit
  bool markdown = false;       ///< --markdown (with --list-figures): README's gallery section
};

struct ParsedOptions {
  std::optional<WorkbenchOptions> options;  ///< empty: exit with `exit_code` after `message`
  QString message;                          ///< help/version text or the error
  int exit_code = 0;                        ///< 0 for --help / --version, 2 for a usage error
};

/// Parses `arguments` (including argv[0]); checks the preset name and the ranges.
ParsedOptions ParseWorkbenchOptions(const QStringList& arguments);

}  // namespace bps::workbench
