#pragma once
/// The thesis' figures and how each is made (issue 14): which presets (or which comparison
/// group) run, how many times, and which parts the figure shows. One entry per figure (or per
/// set of figures the thesis prints as one: "5.26-5.27"); the workbench's Figures menu, the
/// Compare window and `bps-workbench --figure ID` all make a figure from here. The figures the
/// thesis draws by hand (schematics, photographs) have no entry: UnmadeFigures() says which
/// and why.

#include <string>
#include <vector>

namespace bps {

/// What a figure shows; a figure has one or more parts, laid out in this order.
enum class FigurePart {
  /// Each preset's mean return curve (over its runs) rescaled to [0, 1] by its own range,
  /// against iterations (thesis Fig. 5.2: eNAC and GPOMDP with two rewards on one axis).
  kNormalisedReturn,
  /// Each preset's return R, mean +- sd over its runs (a band), against rollouts: equal
  /// computational load (thesis Fig. 5.8). With log_return: -R on a log axis (Fig. 5.34).
  kConvergence,
  /// Run 1's trace of every parameter, one column of panels per preset, one row per
  /// parameter (thesis Fig. 5.6: all algorithms of a group side by side).
  kTraces,
  /// Histograms of run 1's samples of every parameter over the last quarter of the run (the
  /// point estimate's samples), one panel per parameter, presets overlaid; MCMC presets only.
  kHistograms,
  /// Run 1's noise-free test run of each preset's point estimate (metrics/test_run.h), one
  /// panel per signal in `signal_names` (the plant's reported signals when empty), presets
  /// overlaid (thesis Fig. 5.9; 5.26-5.27 the tracking errors; 6.5 the motor torques).
  kTestRuns,
  /// Run 1's test-run end-effector path of each preset against the reference (Fig. 5.28).
  kPaths,
  /// Run 1's last-quarter samples, parameter pair `scatter_pair` (Figs. 5.32, 5.33).
  kScatter,
};

struct FigureSpec {
  std::string id;       ///< file stem and command-line name: "fig-5.8"
  std::string numbers;  ///< "5.8", "5.26-5.27"
  std::string title;    ///< the thesis' caption, shortened (English; translated in the GUI)
  std::vector<FigurePart> parts;
  /// The presets that run (in table 5.3's order, compare/compare_plan.h). A figure of a
  /// comparison group names the group too: its presets are then the group's thesis runs, the
  /// group's members less this project's additions (the group "thesis-5.2-smc"), so a thesis
  /// figure keeps drawing what the thesis drew. Empty presets: the whole group runs.
  std::vector<std::string> presets;
  std::string group;
  /// Runs per preset: the thesis' 5 where it shows sd bands, else 1.
  int runs = 1;
  /// kTestRuns: signal names (states, actions or the plant's output signals), empty for the
  /// plant's reported signals.
  std::vector<std::string> signal_names;
  /// kScatter: the 0-based parameter indices plotted on x and y.
  int scatter_pair[2] = {0, 1};
  /// kConvergence: -R on a log axis instead of R (Fig. 5.34).
  bool log_return = false;
  /// Where our figure differs from the thesis' on purpose, shown beneath it.
  std::string note;
};

/// Every figure, in the thesis' order.
const std::vector<FigureSpec>& FigureCatalog();
/// The entry with this id ("fig-5.8"), or its thesis number ("5.8", also "5.26" for
/// "5.26-5.27"); nullptr if none.
const FigureSpec* FindFigure(const std::string& id_or_number);
/// The figures made from comparison group `group` (FigureSpec::group), for the Compare window.
std::vector<const FigureSpec*> FiguresOfGroup(const std::string& group);

/// A thesis figure that is not made, and why.
struct UnmadeFigure {
  std::string numbers;
  std::string reason;
};
std::vector<UnmadeFigure> UnmadeFigures();

}  // namespace bps
