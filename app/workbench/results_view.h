#pragma once
/// The run's live results as tabs: parameter traces (burn-in shaded, running mean), histograms
/// after burn-in, the return curve, the acceptance rate, the adaptation of an adaptive MCMC run's
/// proposal (acceptance in a growing window, the scale), the time response of the latest test run,
/// the end-effector path when the plant says it tracks a planar path (the pantograph), and the
/// plant animation. MainWindow feeds it the rows it read from the RunBuffer on its refresh timer
/// (RefreshRows) and each new test run (ShowTestRun); every plot is reachable for export (plots()).
/// A policy with many gains (the ballbot's 30) shows the traces and histograms of the parameters
/// chosen in a picker above the tabs (four at a time to start), in pages that scroll.
/// A tempered SMC run (issue 13) has a Stages tab (temperature, ESS and acceptance per stage,
/// the population's histograms at a few stages); its Histograms tab, diagnostics and posterior
/// band are of the newest complete stage's population (the weighted posterior sample at the
/// end) instead of a burn-in share, its traces shade the stages before it, its Acceptance tab
/// is hidden (the Stages tab has each stage's), and the burn-in control is disabled and says so.

#include <vector>

#include <QString>
#include <QWidget>

#include "experiment/experiment.h"
#include "run_buffer.h"
#include "posterior_band.h"
#include "run_diagnostics.h"

class QCheckBox;
class QLabel;
class QSpinBox;
class QTabWidget;

namespace bps::widgets {
class AcceptancePlot;
class AdaptationPlot;
class AnimationView;
class AutocorrelationPanel;
class DiagnosticsTable;
class ParameterHistogramPanel;
class ParameterPicker;
class ParameterTracePanel;
class PathPlot;
class ReturnCurvePlot;
class SmcStagePage;
class TimeResponsePlot;
}  // namespace bps::widgets

namespace bps::workbench {

class DiagnosticsRefresh;
class PosteriorBandRefresh;

/// A plot and the file stem it is exported under ("traces", "return_curve", ...).
struct NamedPlot {
  QString stem;
  QWidget* widget = nullptr;
};

class ResultsView : public QWidget {
  Q_OBJECT

 public:
  explicit ResultsView(QWidget* parent = nullptr);

  /// A new run of `experiment` begins: clears the plots and sets names, units and axes.
  void BeginRun(const bps::Experiment& experiment, const RunInfo& info);
  /// All rows of the run so far (the caller's accumulated copy, which must stay alive until the
  /// next call or BeginRun). Redraws the page in view; the others when they are shown.
  void RefreshRows(const RunRows& rows);
  /// Redraws every stale page (before an export).
  void RefreshAllPages();
  /// Shows the point estimate's test run, and (the "posterior band" box ticked) asks for the
  /// band of kBandDraws posterior draws' test runs from the rows given last, on a thread.
  void ShowTestRun(const TestRun& test_run);
  /// Computes the band now from the rows given last and waits for it (before an export).
  void RefreshBandNow();
  /// The band last shown (steps 0 before the first).
  const TrajectoryBand& band() const { return band_; }
  PosteriorBandRefresh* band_refresh() const { return band_refresh_; }
  /// While a run is live the charts are drawn without antialiasing (measured: a third less of
  /// a redraw's hold on the GUI thread, adaptive_refresh.h) and the traces page redraws one
  /// parameter's plot per refresh, in turn: each hold is then a quarter of the page's for the
  /// cart-pole's four gains, so an e-stop key press that lands in a redraw waits a quarter as
  /// long, and the adaptive refresh comes four times as often, so each plot refreshes about as
  /// often as the whole page did. Smooth and whole again when the run stops (and for export).
  void SetLive(bool live);
  /// While live: redraws the next trace plot still behind the rows (a slow run, such as one on
  /// the device, brings a new row only every few seconds, and every plot must catch up with
  /// it); false when none is behind.
  bool RefreshPending();

  /// Shows the tab named "traces", "histograms", "diagnostics", "autocorrelation", "return",
  /// "acceptance", "adaptation", "stages", "time", "path" or "animation"; false for another
  /// name or a hidden tab.
  bool ShowPage(const QString& name);

  /// Burn-in as a percentage of the iterations done (default 75: the thesis' last quarter).
  void SetBurnInPercent(int percent);
  int burn_in_percent() const;
  /// The burn-in spin box (disabled for a tempered SMC run, which has none).
  QSpinBox* burn_in_box() const { return burn_in_; }

  /// Computes the diagnostics of the rows now, on this thread, and shows them (before an
  /// export; a live run has them recomputed on a thread about once a second instead).
  void RefreshDiagnosticsNow();
  /// The diagnostics last shown (empty parameters before the first).
  const RunDiagnostics& diagnostics() const { return diagnostics_result_; }
  /// Chains in the rows last given (0 before any).
  int chain_count() const { return chains_; }

  /// The plots that are meaningful for the current experiment, for export.
  std::vector<NamedPlot> plots() const;
  /// Gives every tab page the size of the visible one: a page that was never shown is still
  /// 100 x 30 pixels, and would export as a stamp.
  void LayOutHiddenPages() const;

  QTabWidget* tabs() const { return tabs_; }
  bps::widgets::ParameterTracePanel* traces() const { return traces_; }
  bps::widgets::ParameterHistogramPanel* histograms() const { return histograms_; }
  bps::widgets::ReturnCurvePlot* return_curve() const { return return_curve_; }
  bps::widgets::AcceptancePlot* acceptance() const { return acceptance_; }
  bps::widgets::AdaptationPlot* adaptation() const { return adaptation_; }
  bps::widgets::ParameterPicker* parameter_picker() const { return picker_; }
  bps::widgets::TimeResponsePlot* time_response() const { return time_response_; }
  bps::widgets::DiagnosticsTable* diagnostics_table() const { return diagnostics_; }
  bps::widgets::AutocorrelationPanel* autocorrelation() const { return autocorrelation_; }
  DiagnosticsRefresh* diagnostics_refresh() const { return diagnostics_refresh_; }
  /// "Histograms per chain" (shown when the run has more than one chain).
  QCheckBox* per_chain_box() const { return per_chain_; }
  bps::widgets::PathPlot* path() const { return path_; }
  bps::widgets::AnimationView* animation() const { return animation_; }
  /// The Stages tab's page (shown for a tempered SMC run only).
  bps::widgets::SmcStagePage* stages() const { return stages_; }
  /// M, the records per stage of a tempered SMC run; 0 for any other run.
  int smc_population() const { return smc_population_; }
  /// A tempered SMC run: the first row of the newest complete stage (what the Histograms tab
  /// shows from); -1 before one is complete or for another run.
  int smc_histogram_first_row() const { return smc_first_row_; }

 private:
  // Pages whose plots are drawn from the rows (bits of stale_pages_).
  static constexpr unsigned kTracesPage = 1, kHistogramsPage = 2, kReturnPage = 4,
                            kAcceptancePage = 8, kAdaptationPage = 16, kStagesPage = 32,
                            kAllPages = 63;
  void ApplyBurnIn();
  // The first iteration kept after burn-in: the newest complete stage's first record for a tempered
  // SMC run (smc_first_row_ updated), else burn_in_ percent of the rows.
  int KeptFromIteration();
  // A tempered SMC run's newest complete stage's records (empty before one, or another run):
  // what its histograms, diagnostics and posterior band are of.
  RunRows NewestPopulation();
  // `full`: every plot of the page; otherwise, while live, one trace plot per call (below).
  void RefreshVisiblePage(bool full = true);
  void RefreshPage(unsigned page, bool full = true);
  void ShowPath(const TestRun& test_run);
  // Starts the diagnostics' computation when the refresh may (about once a second); else
  // remembers that they are behind. `force`: queue it whatever the interval (the run's end).
  void RequestDiagnostics(bool force);
  void ShowDiagnostics(const RunDiagnostics& diagnostics);
  // The picker's choice: shows those traces and histograms and redraws them.
  void ApplyParameterSelection();
  // The next shown trace plot at or after next_trace_ (round robin); -1 when none is shown.
  int NextShownTrace();

  bps::Experiment experiment_;
  const RunRows* source_ = nullptr;  // the caller's rows (RefreshRows)
  bool autoplay_ = false;  // play the animation when the run's first test run arrives
  unsigned stale_pages_ = 0;
  bool live_ = false;
  int next_trace_ = 0;    // the trace plot the next live refresh redraws
  int traces_behind_ = 0;  // trace plots not redrawn since the rows last grew
  int rows_ = 0;
  int first_iteration_ = 0;
  QTabWidget* tabs_ = nullptr;
  QSpinBox* burn_in_ = nullptr;
  QLabel* burn_in_label_ = nullptr;
  bps::widgets::SmcStagePage* stages_ = nullptr;
  QWidget* stages_page_ = nullptr;
  int smc_population_ = 0;
  int smc_first_row_ = -1;
  bps::widgets::ParameterTracePanel* traces_ = nullptr;
  bps::widgets::ParameterHistogramPanel* histograms_ = nullptr;
  bps::widgets::ReturnCurvePlot* return_curve_ = nullptr;
  bps::widgets::AcceptancePlot* acceptance_ = nullptr;
  bps::widgets::AdaptationPlot* adaptation_ = nullptr;
  bps::widgets::ParameterPicker* picker_ = nullptr;
  bool has_scale_ = false;
  bps::widgets::TimeResponsePlot* time_response_ = nullptr;
  bps::widgets::PathPlot* path_ = nullptr;
  bps::widgets::AnimationView* animation_ = nullptr;
  QWidget* traces_page_ = nullptr;
  QWidget* acceptance_page_ = nullptr;
  QWidget* histograms_page_ = nullptr;
  QWidget* adaptation_page_ = nullptr;
  QWidget* path_page_ = nullptr;
  bps::widgets::DiagnosticsTable* diagnostics_ = nullptr;
  bps::widgets::AutocorrelationPanel* autocorrelation_ = nullptr;
  QWidget* autocorrelation_page_ = nullptr;
  DiagnosticsRefresh* diagnostics_refresh_ = nullptr;
  PosteriorBandRefresh* band_refresh_ = nullptr;
  TrajectoryBand band_;
  void RequestBand();
  QCheckBox* per_chain_ = nullptr;
  QStringList parameter_names_;
  RunDiagnostics diagnostics_result_;
  bool diagnostics_behind_ = false;
  int chains_ = 0;
};

}  // namespace bps::workbench
