#include "results_view.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <type_traits>

#include <QAreaSeries>
#include <QChartView>
#include <QCheckBox>
#include <QCoreApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QSpinBox>
#include <QTabWidget>
#include <QValueAxis>
#include <QVBoxLayout>

#include "adaptation_settings.h"
#include "chain_rows.h"
#include "diagnostics_refresh.h"
#include "posterior_band_refresh.h"
#include "animation/animation_view.h"
#include "qt_strings.h"
#include "animation/plant_drawing_registry.h"
#include "experiment/types/algorithms/smc_tempered_type.h"
#include "metrics/planar_path.h"
#include "plots/acceptance_plot.h"
#include "plots/adaptation_plot.h"
#include "plots/autocorrelation_plot.h"
#include "plots/diagnostics_table.h"
#include "plots/histogram_plot.h"
#include "plots/parameter_histogram_panel.h"
#include "plots/parameter_picker.h"
#include "plots/parameter_trace_panel.h"
#include "plots/path_plot.h"
#include "plots/return_curve_plot.h"
#include "plots/smc_stage_page.h"
#include "plots/smc_stage_histogram_panel.h"
#include "plots/smc_stage_table.h"
#include "plots/time_response_plot.h"
#include "plots/trace_plot.h"

namespace bps::workbench {
namespace {

// The Path tab is shown when the plant says it tracks a planar path.
bool PlantHasPlanarPath(const bps::Experiment& experiment) {
  try {
    const bps::ExperimentModel model(experiment);
    return bps::HasPlanarPath(model.plant());
  } catch (const bps::ExperimentError&) {
    return false;  // a run starts from a valid experiment; nothing to show otherwise
  }
}

// The time response starts on what the plant's task names (the pantograph's errors and motor
// torques, the ballbot's tilts and torques), else its reported signals; none named: every
// state and action.
QStringList DefaultTimeSignals(const bps::Experiment& experiment) {
  try {
    const bps::ExperimentModel model(experiment);
    const bps::PlantTask task = model.plant().task();
    return ToQStringList(task.time_response_signals.empty() ? task.reported_signals
                                                            : task.time_response_signals);
  } catch (const bps::ExperimentError&) {
    return {};
  }
}

// The unit of each gain (Policy::parameter_units: "N/rad", "N s/m", "1/s^2"), for the trace
// and histogram axes; empty when the run's parameters are not the policy's (then no unit is
// guessed).
QStringList ParameterUnits(const bps::Experiment& experiment, const QStringList& names) {
  try {
    const bps::ExperimentModel model(experiment);
    const bps::Policy& policy = model.policy();
    if (ToQStringList(policy.parameter_names()) != names) return {};
    return ToQStringList(
        policy.parameter_units(model.plant().state_units(), model.plant().action_units()));
  } catch (const bps::ExperimentError&) {
    return {};
  }
}

// Each row of traces or histograms at least this tall (px): many plots scroll, not shrink
// (below about 250 px a chart's title, legend and axes leave no room for its data).
constexpr int kMinimumPlotRowHeight = 260;
// More plots shown than this: three columns, not two, so that 30 scroll through 10 rows.
constexpr int kTwoColumnPlots = 8;

// Rows [first, end) of `rows` (a tempered SMC run's newest population) as rows of their own.
RunRows SliceRows(const RunRows& rows, int first, int end) {
  const auto cut = [first, end](const auto& column) {
    using Column = std::decay_t<decltype(column)>;
    if (static_cast<int>(column.size()) < end) return Column{};
    return Column(column.begin() + first, column.begin() + end);
  };
  RunRows slice;
  slice.iteration = cut(rows.iteration);
  slice.chain = cut(rows.chain);
  for (const std::vector<double>& column : rows.theta) slice.theta.push_back(cut(column));
  slice.objective = cut(rows.objective);
  slice.accepted = cut(rows.accepted);
  slice.running_acceptance = cut(rows.running_acceptance);
  return slice;
}

QScrollArea* Scrolling(QWidget* content, QWidget* parent) {
  auto* area = new QScrollArea(parent);
  area->setWidgetResizable(true);
  area->setFrameShape(QFrame::NoFrame);
  area->setWidget(content);
  return area;
}

}  // namespace

ResultsView::ResultsView(QWidget* parent) : QWidget(parent) {
  traces_ = new bps::widgets::ParameterTracePanel(this);
  histograms_ = new bps::widgets::ParameterHistogramPanel(this);
  return_curve_ = new bps::widgets::ReturnCurvePlot(this);
  acceptance_ = new bps::widgets::AcceptancePlot(this);
  adaptation_ = new bps::widgets::AdaptationPlot(this);
  picker_ = new bps::widgets::ParameterPicker(this);
  picker_->hide();  // until a run has more parameters than fit (BeginRun)
  time_response_ = new bps::widgets::TimeResponsePlot(this);
  path_ = new bps::widgets::PathPlot(this);
  animation_ = new bps::widgets::AnimationView(this);
  diagnostics_ = new bps::widgets::DiagnosticsTable(this);
  diagnostics_->SetThresholds(kRhatWarning, kEssPerChainWarning);
  autocorrelation_ = new bps::widgets::AutocorrelationPanel(this);
  diagnostics_refresh_ = new DiagnosticsRefresh(this);
  connect(diagnostics_refresh_, &DiagnosticsRefresh::Ready, this,
          [this](const RunDiagnostics& diagnostics) { ShowDiagnostics(diagnostics); });
  band_refresh_ = new PosteriorBandRefresh(this);
  connect(band_refresh_, &PosteriorBandRefresh::Ready, this, [this](const TrajectoryBand& band) {
    band_ = band;
    time_response_->SetBand(band.steps, band.signal_count, band.dt, band.median, band.low, band.high,
                            band.draws);
  });
  // A band asked for when the box is ticked; unticked, none is computed.
  connect(time_response_, &bps::widgets::TimeResponsePlot::BandToggled, this, [this](bool on) {
    if (on && !time_response_->has_band()) RequestBand();
  });
  per_chain_ = new QCheckBox(tr("Histograms per chain"), this);
  per_chain_->setToolTip(tr("One histogram line per chain instead of the pooled samples"));
  per_chain_->hide();  // until a run has more than one chain
  connect(per_chain_, &QCheckBox::toggled, this, [this](bool on) { histograms_->SetPerChain(on); });

  burn_in_ = new QSpinBox(this);
  burn_in_->setRange(0, 99);
  burn_in_->setValue(75);
  burn_in_->setSuffix(QStringLiteral(" %"));
  burn_in_->setToolTip(tr("Samples discarded as burn-in, as a share of the iterations so far. "
                          "75 % keeps the last quarter, the thesis' point estimate."));
  // Above the tabs: the burn-in shades the traces and cuts the histograms alike.
  auto* controls = new QHBoxLayout;
  burn_in_label_ = new QLabel(tr("Burn-in (traces and histograms):"), this);
  controls->addWidget(burn_in_label_);
  controls->addWidget(burn_in_);
  controls->addSpacing(24);
  controls->addWidget(picker_);
  controls->addSpacing(24);
  controls->addWidget(per_chain_);
  controls->addStretch(1);

  tabs_ = new QTabWidget(this);
  traces_page_ = Scrolling(traces_, this);
  histograms_page_ = Scrolling(histograms_, this);
  tabs_->addTab(traces_page_, tr("Traces"));
  tabs_->addTab(histograms_page_, tr("Histograms"));
  stages_ = new bps::widgets::SmcStagePage(this);
  stages_page_ = Scrolling(stages_, this);
  tabs_->addTab(stages_page_, tr("Stages"));
  tabs_->setTabVisible(tabs_->indexOf(stages_page_), false);  // a tempered SMC run's (BeginRun)
  tabs_->addTab(diagnostics_, tr("Diagnostics"));
  autocorrelation_page_ = Scrolling(autocorrelation_, this);
  tabs_->addTab(autocorrelation_page_, tr("Autocorrelation"));
  tabs_->addTab(return_curve_, tr("Return"));
  acceptance_page_ = acceptance_;
  tabs_->addTab(acceptance_, tr("Acceptance"));
  adaptation_page_ = adaptation_;
  tabs_->addTab(adaptation_page_, tr("Adaptation"));
  tabs_->addTab(time_response_, tr("Time response"));
  path_page_ = path_;
  tabs_->addTab(path_, tr("Path"));
  tabs_->addTab(animation_, tr("Animation"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(controls);
  layout->addWidget(tabs_, 1);

  connect(tabs_, &QTabWidget::currentChanged, this, [this] { RefreshVisiblePage(); });
  connect(burn_in_, &QSpinBox::valueChanged, this, [this] { ApplyBurnIn(); });
  connect(picker_, &bps::widgets::ParameterPicker::SelectionChanged, this,
          [this] { ApplyParameterSelection(); });
}

void ResultsView::BeginRun(const bps::Experiment& experiment, const RunInfo& info) {
  experiment_ = experiment;
  source_ = nullptr;
  autoplay_ = true;
  rows_ = 0;
  stale_pages_ = 0;
  const QStringList names = ToQStringList(info.parameter_names);
  parameter_names_ = names;
  chains_ = 0;
  per_chain_->hide();
  diagnostics_refresh_->Cancel();
  diagnostics_result_ = RunDiagnostics{};
  diagnostics_behind_ = false;
  diagnostics_->Clear(names);
  band_refresh_->Cancel();
  band_ = TrajectoryBand{};
  autocorrelation_->SetParameters(names);
  const QStringList units = ParameterUnits(experiment, names);
  traces_->SetParameters(names, units);
  histograms_->SetParameters(names, units);
  picker_->SetParameters(names);  // -> ApplyParameterSelection
  picker_->setVisible(picker_->needed());
  // Few parameters share the page as before; many keep a readable height and scroll.
  traces_->SetMinimumRowHeight(picker_->needed() ? kMinimumPlotRowHeight : 0);
  autocorrelation_->SetMinimumRowHeight(picker_->needed() ? kMinimumPlotRowHeight : 0);
  histograms_->SetMinimumRowHeight(picker_->needed() ? kMinimumPlotRowHeight : 0);
  // The runner says what its curve is (title and axes, translated here).
  first_iteration_ = info.first_iteration;
  const auto translate = [](const char* text) {
    return QCoreApplication::translate(bps::kRunObjectiveContext, text);
  };
  return_curve_->SetTitle(translate(info.objective.title));
  return_curve_->SetAxisTitles(translate(info.objective.iterations),
                               translate(info.objective.axis));
  return_curve_->SetSingleRun(nullptr, 0, first_iteration_);
  acceptance_->SetData(nullptr, 0, 1);
  // A tempered SMC run: the Stages tab, M records per stage. Its per-record "accepted" (a
  // particle moved at least once in its stage) is no MH chain's acceptance: the Stages tab
  // shows each stage's move acceptance instead of the Acceptance tab.
  const bool smc = experiment.algorithm.Holds<bps::SmcTemperedSpec>();
  smc_population_ = 0;
  smc_first_row_ = -1;
  if (smc) {
    const bps::TemperedSmcOptions& options = experiment.algorithm.As<bps::SmcTemperedSpec>().smc;
    smc_population_ = std::max(options.particles, 1);
    stages_->BeginRun(names, units, smc_population_,
                      options.schedule.empty() ? options.target_ess_fraction
                                               : std::numeric_limits<double>::quiet_NaN());
    stages_->histograms()->SetMinimumRowHeight(kMinimumPlotRowHeight);
    // The traces' x axis: the records in stage-then-particle order.
    for (int k = 0; k < traces_->plot_count(); ++k) {
      bps::widgets::TracePlot* plot = traces_->plot(k);
      // Short: a quarter-window plot cuts a longer title ("record (stage × 200 + ...").
      plot->SetAxisTitles(tr("record, %1 a stage").arg(smc_population_),
                          plot->y_axis()->titleText());
    }
  }
  tabs_->setTabVisible(tabs_->indexOf(stages_page_), smc);
  burn_in_->setEnabled(!smc);
  burn_in_label_->setEnabled(!smc);
  const QString burn_in_tip =
      smc ? tr("A tempered SMC run has no burn-in: the histograms, the diagnostics and the "
               "posterior band are of the newest complete stage's population (at the end, the "
               "weighted posterior sample), and the traces shade the stages before it. The "
               "Stages tab shows every stage.")
          : tr("Samples discarded as burn-in, as a share of the iterations so far. "
               "75 % keeps the last quarter, the thesis' point estimate.");
  burn_in_->setToolTip(burn_in_tip);
  burn_in_label_->setToolTip(burn_in_tip);
  burn_in_label_->setText(smc ? tr("Burn-in: none for SMC (see the tooltip)")
                              : tr("Burn-in (traces and histograms):"));
  tabs_->setTabVisible(tabs_->indexOf(acceptance_page_), info.has_acceptance && !smc);
  // The adaptation page: an MCMC run that adapts its proposal (it has a scale column). A plain
  // run's acceptance is the Acceptance tab's; one more tab would crowd a narrow window.
  has_scale_ = info.has_scale;
  const AdaptationSettings adaptation = ReadAdaptationSettings(experiment);
  adaptation_->SetPreRunEnd(adaptation.pre_run);
  adaptation_->SetTargetAcceptance(adaptation.target_acceptance);
  adaptation_->SetData(nullptr, nullptr, 0, 1);
  tabs_->setTabVisible(tabs_->indexOf(adaptation_page_), info.has_acceptance && has_scale_);
  time_response_->SetDefaultSignals(DefaultTimeSignals(experiment));
  tabs_->setTabVisible(tabs_->indexOf(path_page_), PlantHasPlanarPath(experiment));
  // The previous run's test run belongs to another plant (another state size): drop it before
  // the new drawing sees it.
  animation_->SetTrajectory(bps::Trajectory{});
  animation_->SetDrawing(bps::widgets::MakePlantDrawing(experiment));
  time_response_->SetTrajectory(bps::Trajectory{}, {}, {});
  path_->SetPaths(nullptr, 0, nullptr, 0);
}

void ResultsView::RefreshRows(const RunRows& rows) {
  source_ = &rows;
  rows_ = rows.size();
  if (rows_ == 0) return;
  first_iteration_ = rows.iteration.front();
  const int chains = ChainCount(rows);
  if (chains != chains_) {
    chains_ = chains;
    per_chain_->setVisible(chains_ > 1);
  }
  RequestDiagnostics(/*force=*/false);
  stale_pages_ = kAllPages;
  traces_behind_ = traces_->shown_count();
  RefreshVisiblePage(/*full=*/!live_);
}

bool ResultsView::RefreshPending() {
  if (!live_ || traces_behind_ <= 0 || tabs_->currentWidget() != traces_page_) return false;
  RefreshPage(kTracesPage, /*full=*/false);
  return true;
}

void ResultsView::RefreshAllPages() {
  RefreshDiagnosticsNow();
  for (unsigned page : {kTracesPage, kHistogramsPage, kReturnPage, kAcceptancePage,
                        kAdaptationPage, kStagesPage}) {
    RefreshPage(page);
  }
}

void ResultsView::RefreshVisiblePage(bool full) {
  QWidget* current = tabs_->currentWidget();
  if (current == traces_page_) RefreshPage(kTracesPage, full);
  if (current == histograms_page_) RefreshPage(kHistogramsPage);
  if (current == return_curve_) RefreshPage(kReturnPage);
  if (current == acceptance_page_) RefreshPage(kAcceptancePage);
  if (current == adaptation_page_) RefreshPage(kAdaptationPage);
  if (current == stages_page_) RefreshPage(kStagesPage);
}

int ResultsView::NextShownTrace() {
  const int count = traces_->plot_count();
  for (int step = 0; step < count; ++step) {
    const int k = next_trace_++ % count;
    if (traces_->plot_shown(k)) return k;
  }
  return -1;
}

void ResultsView::ApplyParameterSelection() {
  const int columns = picker_->selected_count() > kTwoColumnPlots ? 3 : 2;
  traces_->SetColumns(columns);
  histograms_->SetColumns(columns);
  autocorrelation_->SetColumns(columns);
  traces_->SetShown(picker_->selection());
  histograms_->SetShown(picker_->selection());
  autocorrelation_->SetShown(picker_->selection());
  stages_->histograms()->SetColumns(columns);
  stages_->histograms()->SetShown(picker_->selection());
  // The plots shown now may never have been drawn (hidden plots are skipped).
  stale_pages_ |= kTracesPage | kHistogramsPage | kStagesPage;
  traces_behind_ = traces_->shown_count();
  RefreshVisiblePage();
}

// Only the page in view is redrawn on each refresh; the others are marked stale and drawn when
// shown (or exported): a 50,000-row run then costs one page's decimation per tick, not four.
void ResultsView::RefreshPage(unsigned page, bool full) {
  if ((stale_pages_ & page) == 0 || source_ == nullptr || source_->size() == 0) return;
  stale_pages_ &= ~page;
  if (chains_ > 1 && (page == kTracesPage || page == kHistogramsPage)) {
    // Several chains: each plot gets one series per chain, the burn-in of each chain's own
    // iterations (the rows of all chains together would put it K times too late). Whole
    // pages: the live one-plot-per-refresh turn is for one chain's 30 gains.
    stale_pages_ &= ~page;
    rows_ = source_->size();
    const ChainColumns chains = SplitChains(*source_);
    const int burn_in = BurnInIteration(chains, burn_in_->value());
    const int first = *std::min_element(chains.first_iteration.begin(),
                                        chains.first_iteration.end());
    if (page == kTracesPage) {
      traces_behind_ = 0;
      traces_->SetChainColumns(chains.theta, first);
      traces_->SetBurnIn(burn_in);
    } else {
      histograms_->SetChainColumns(chains.theta, chains.first_iteration);
      histograms_->SetBurnIn(burn_in);
    }
    return;
  }
  if (page == kTracesPage && !full && traces_->shown_count() > 1) {
    const RunRows& rows = *source_;
    rows_ = rows.size();
    const int k = NextShownTrace();
    traces_behind_ = std::max(0, traces_behind_ - 1);
    if (k >= 0 && k < static_cast<int>(rows.theta.size())) {
      traces_->plot(k)->SetData(rows.theta[k].data(), static_cast<int>(rows.theta[k].size()),
                                first_iteration_);
      traces_->plot(k)->SetBurnIn(KeptFromIteration());
    }
    // The others are a refresh or three behind until their turn; the page stays stale so that
    // a full refresh (the run's end, an export, the tab shown) redraws them all.
    stale_pages_ |= kTracesPage;
    return;
  }
  rows_ = source_->size();  // the caller may have cleared its rows since RefreshRows
  const RunRows& rows = *source_;
  const int burn_in = KeptFromIteration();
  if (page == kTracesPage) {
    traces_behind_ = 0;
    traces_->SetParameterColumns(rows.theta, first_iteration_);
    traces_->SetBurnIn(burn_in);
  } else if (page == kHistogramsPage) {
    if (smc_population_ <= 0) {
      histograms_->SetParameterColumns(rows.theta, first_iteration_);
      histograms_->SetBurnIn(burn_in);
    } else {
      // The newest complete stage's records only: a later stage's first records (read while
      // the worker hands them out) are not yet a population.
      const int first = std::max(smc_first_row_, 0);
      const int end = smc_first_row_ >= 0 ? std::min(first + smc_population_, rows_) : 0;
      std::vector<std::vector<double>> population;
      for (const std::vector<double>& column : rows.theta) {
        population.emplace_back(column.begin() + first, column.begin() + end);
      }
      histograms_->SetParameterColumns(population, burn_in);
      histograms_->SetBurnIn(burn_in);
      // Say which population the histograms are (the plots' own name is "after burn-in").
      const auto row = static_cast<std::size_t>(std::max(smc_first_row_, 0));
      const bool known = smc_first_row_ >= 0 && rows.values.size() > bps::widgets::kSmcBeta &&
                         row < rows.values[bps::widgets::kSmcBeta].size();
      const QString name =
          known ? tr("population of stage %1 (β %2)")
                      .arg(std::lround(rows.values[bps::widgets::kSmcStage][row]))
                      .arg(rows.values[bps::widgets::kSmcBeta][row], 0, 'g', 3)
                : tr("no complete stage yet");
      for (int k = 0; k < histograms_->plot_count(); ++k) {
        histograms_->plot(k)->histogram_series()->setName(name);
      }
    }
  } else if (page == kStagesPage) {
    if (smc_population_ > 0) stages_->SetRows(rows.theta, rows.values);
  } else if (page == kReturnPage) {
    return_curve_->SetSingleRun(rows.objective.data(), rows_, first_iteration_);
  } else if (page == kAcceptancePage || page == kAdaptationPage) {
    QWidget* tab = page == kAcceptancePage ? acceptance_page_ : adaptation_page_;
    if (!tabs_->isTabVisible(tabs_->indexOf(tab))) return;
    // Several chains interleave their rows: these pages show chain 1's own (their axis is
    // the iteration; each chain's acceptance is the diagnostics' business).
    const bool several = chains_ > 1 && static_cast<int>(rows.chain.size()) == rows_;
    std::vector<int> picked;
    for (int r = 0; r < rows_; ++r) {
      if (!several || rows.chain[r] == 0) picked.push_back(r);
    }
    const int chain_rows = static_cast<int>(picked.size());
    // Proposals only: PMMH's row 0 is the initial state.
    const int skip = std::min(first_iteration_ == 0 ? 1 : 0, chain_rows);
    const int count = chain_rows - skip;
    std::unique_ptr<bool[]> flags(new bool[count + 1]);
    std::vector<double> scale;
    const bool scaled = has_scale_ && static_cast<int>(rows.scale.size()) == rows_;
    for (int i = 0; i < count; ++i) {
      const int r = picked[static_cast<std::size_t>(skip + i)];
      flags[i] = rows.accepted[r] != 0;
      if (scaled) scale.push_back(rows.scale[r]);
    }
    if (page == kAcceptancePage) {
      acceptance_->SetData(flags.get(), count, first_iteration_ + skip);
      // The plot's own title for one chain (in its translation context).
      acceptance_->SetTitle(
          several ? tr("Acceptance rate of chain 1 (of %1)").arg(chains_)
                  : QCoreApplication::translate("bps::widgets::AcceptancePlot", "Acceptance rate"));
    } else {
      adaptation_->SetData(flags.get(), scaled ? scale.data() : nullptr, count,
                           first_iteration_ + skip);
    }
  }
}

void ResultsView::RequestDiagnostics(bool force) {
  if (source_ == nullptr || source_->size() == 0) return;
  if (!force && diagnostics_refresh_->busy()) {
    diagnostics_behind_ = true;  // asked again when this computation is shown
    return;
  }
  diagnostics_behind_ = false;
  if (smc_population_ > 0) {
    // A tempered SMC run: the figures of the newest complete stage's population, the sample
    // the histograms show (a burn-in share of every stage's records would mix temperatures).
    const RunRows population = NewestPopulation();
    if (population.size() > 0) diagnostics_refresh_->Request(population, 0);
    return;
  }
  diagnostics_refresh_->Request(*source_, burn_in_->value());
}

RunRows ResultsView::NewestPopulation() {
  if (source_ == nullptr || smc_population_ <= 0) return {};
  rows_ = source_->size();
  KeptFromIteration();
  if (smc_first_row_ < 0) return {};
  return SliceRows(*source_, smc_first_row_,
                   std::min(smc_first_row_ + smc_population_, source_->size()));
}

void ResultsView::ShowDiagnostics(const RunDiagnostics& diagnostics) {
  diagnostics_result_ = diagnostics;
  diagnostics_->SetDiagnostics(
      parameter_names_, diagnostics.parameters, diagnostics.chains, diagnostics.draws_per_chain,
      tr("%1 rows in all, burn-in up to iteration %2; computed in %3 ms")
          .arg(diagnostics.rows)
          .arg(diagnostics.burn_in)
          .arg(diagnostics.seconds * 1e3, 0, 'f', 0));
  autocorrelation_->SetData(diagnostics.autocorrelation);
  if (diagnostics_behind_) RequestDiagnostics(/*force=*/false);
}

void ResultsView::RefreshDiagnosticsNow() {
  if (source_ == nullptr || source_->size() == 0) return;
  diagnostics_refresh_->Cancel();  // a running one would show older rows after this
  if (smc_population_ > 0) {
    const RunRows population = NewestPopulation();
    if (population.size() == 0) return;
    const ChainColumns chains = SplitChains(population);
    ShowDiagnostics(ComputeRunDiagnostics(chains, BurnInIteration(chains, 0)));
    return;
  }
  const ChainColumns chains = SplitChains(*source_);
  ShowDiagnostics(ComputeRunDiagnostics(chains, BurnInIteration(chains, burn_in_->value())));
}

void ResultsView::RequestBand() {
  if (!time_response_->band_shown() || source_ == nullptr || source_->size() == 0) return;
  std::vector<Eigen::VectorXd> thetas;
  if (smc_population_ > 0) {
    // A tempered SMC run: the draws are the newest complete stage's population.
    thetas = PosteriorDraws(NewestPopulation(), 0, kBandDraws);
  } else {
    thetas = PosteriorDraws(*source_, burn_in_->value(), kBandDraws);
  }
  if (thetas.empty()) return;
  band_refresh_->Request(experiment_, std::move(thetas));
}

void ResultsView::RefreshBandNow() {
  RequestBand();
  band_refresh_->WaitForIdle();
}

void ResultsView::ShowTestRun(const TestRun& test_run) {
  const bps::Trajectory& trajectory = test_run.trajectory;
  try {
    const bps::ExperimentModel model(experiment_);
    // The plant's own names, units and outputs, drawn in its display units.
    time_response_->SetTrajectory(trajectory, model.plant(), experiment_.plant.type());
    if (bps::HasPlanarPath(model.plant())) {
      const bps::PlanarPath path = bps::ComputePlanarPath(model, trajectory);
      path_->SetPaths(path.reference_xy.data(), static_cast<int>(path.reference_xy.size() / 2),
                      path.actual_xy.data(), static_cast<int>(path.actual_xy.size() / 2));
    }
  } catch (const bps::ExperimentError&) {
    return;  // the experiment was valid when the run started; nothing to show otherwise
  }
  time_response_->SetSource(test_run.iteration,
                            std::vector<double>(test_run.theta.data(),
                                                test_run.theta.data() + test_run.theta.size()));
  RequestBand();
  animation_->SetTrajectory(trajectory);
  // The first test run of a run starts the animation: a teacher should not have to find Play.
  if (autoplay_) {
    autoplay_ = false;
    animation_->Play();
  }
}

bool ResultsView::ShowPage(const QString& name) {
  const std::vector<std::pair<QString, QWidget*>> pages = {
      {QStringLiteral("traces"), traces_page_},       {QStringLiteral("histograms"), histograms_page_},
      {QStringLiteral("diagnostics"), diagnostics_},
      {QStringLiteral("autocorrelation"), autocorrelation_page_},
      {QStringLiteral("return"), return_curve_},      {QStringLiteral("acceptance"), acceptance_page_},
      {QStringLiteral("adaptation"), adaptation_page_},
      {QStringLiteral("stages"), stages_page_},
      {QStringLiteral("time"), time_response_},       {QStringLiteral("path"), path_page_},
      {QStringLiteral("animation"), animation_}};
  for (const auto& [page_name, page] : pages) {
    if (page_name != name) continue;
    const int index = tabs_->indexOf(page);
    if (!tabs_->isTabVisible(index)) return false;
    tabs_->setCurrentIndex(index);
    return true;
  }
  return false;
}

void ResultsView::SetLive(bool live) {
  live_ = live;
  for (QChartView* view : findChildren<QChartView*>()) {
    view->setRenderHint(QPainter::Antialiasing, !live);
  }
  if (!live && source_ != nullptr) {
    traces_behind_ = 0;
    stale_pages_ = kAllPages;
    RefreshVisiblePage(/*full=*/true);
    RequestDiagnostics(/*force=*/true);  // the last rows' figures, whatever the interval
  }
}

void ResultsView::SetBurnInPercent(int percent) { burn_in_->setValue(percent); }
int ResultsView::burn_in_percent() const { return burn_in_->value(); }

int ResultsView::KeptFromIteration() {
  if (smc_population_ <= 0) return first_iteration_ + rows_ * burn_in_->value() / 100;
  smc_first_row_ = -1;
  if (source_ == nullptr) return first_iteration_;
  const bps::widgets::SmcStageTable table = bps::widgets::ReadSmcStages(source_->values);
  const int newest = table.NewestComplete(smc_population_);
  if (newest < 0) return first_iteration_ + rows_;  // nothing complete: nothing counted yet
  smc_first_row_ = table.first_row[static_cast<std::size_t>(newest)];
  return source_->iteration[static_cast<std::size_t>(smc_first_row_)];
}

void ResultsView::ApplyBurnIn() {
  RequestDiagnostics(/*force=*/true);
  stale_pages_ |= kTracesPage | kHistogramsPage;
  RefreshVisiblePage();
}

void ResultsView::LayOutHiddenPages() const {
  QSize size = tabs_->currentWidget() != nullptr ? tabs_->currentWidget()->size() : QSize();
  if (size.width() < 400 || size.height() < 300) size = QSize(1000, 700);
  for (int index = 0; index < tabs_->count(); ++index) {
    QWidget* page = tabs_->widget(index);
    if (page->isVisible()) continue;
    page->resize(size);
    if (page->layout() != nullptr) page->layout()->activate();
  }
  // A hidden scroll area resizes its content only when shown: size the grids as it would.
  for (QWidget* grid : {static_cast<QWidget*>(traces_), static_cast<QWidget*>(histograms_),
                        static_cast<QWidget*>(autocorrelation_), static_cast<QWidget*>(stages_)}) {
    if (grid->isVisible()) continue;
    grid->resize(size.width(), std::max(size.height(), grid->minimumSizeHint().height()));
    if (grid->layout() != nullptr) grid->layout()->activate();
  }
}

std::vector<NamedPlot> ResultsView::plots() const {
  std::vector<NamedPlot> plots{{QStringLiteral("traces"), traces_},
                               {QStringLiteral("histograms"), histograms_},
                               {QStringLiteral("diagnostics"), diagnostics_},
                               {QStringLiteral("autocorrelation"), autocorrelation_},
                               {QStringLiteral("return_curve"), return_curve_}};
  if (tabs_->isTabVisible(tabs_->indexOf(acceptance_page_))) {
    plots.push_back({QStringLiteral("acceptance"), acceptance_});
  }
  if (tabs_->isTabVisible(tabs_->indexOf(adaptation_page_))) {
    plots.push_back({QStringLiteral("adaptation"), adaptation_});
  }
  if (tabs_->isTabVisible(tabs_->indexOf(stages_page_))) {
    plots.push_back({QStringLiteral("stages"), stages_});
  }
  plots.push_back({QStringLiteral("time_response"), time_response_->page()});
  if (tabs_->isTabVisible(tabs_->indexOf(path_page_))) {
    plots.push_back({QStringLiteral("path"), path_});
  }
  return plots;
}

}  // namespace bps::workbench
