#include "compare_window.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include <QComboBox>
#include <QMenu>
#include <QToolButton>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include "compare/compare_table.h"
#include "experiment/presets/presets.h"
#include "export/csv_table.h"
#include "export/plot_export.h"
#include "figure_window.h"
#include "figures/figure_catalog.h"
#include "plots/return_curve_plot.h"

namespace bps::workbench {
namespace {

// Mean ± sd of the finite values; a run whose test run diverged is left out. `scale` converts
// the unit (m s to mm s for the pantograph).
QString FormatMeanSd(const bps::MeanSd& moments, double scale) {
  if (moments.finite() == 0) return QStringLiteral("—");
  if (moments.finite() == 1) return QString::number(scale * moments.mean, 'g', 5);
  return QStringLiteral("%1 ± %2")
      .arg(scale * moments.mean, 0, 'g', 5)
      .arg(scale * moments.sd, 0, 'g', 3);
}

}  // namespace

CompareWindow::CompareWindow(QWidget* parent) : QWidget(parent) {
  setWindowTitle(tr("Compare algorithms"));
  group_ = new QComboBox(this);
  for (const std::string& group : bps::PresetGroups()) {
    group_->addItem(QString::fromStdString(group));
  }
  group_->setToolTip(tr("The presets sharing a comparison group: one plant and reward, "
                        "several algorithms with equal rollout budgets."));
  runs_ = new QSpinBox(this);
  runs_->setRange(1, 100);
  runs_->setValue(5);
  runs_->setToolTip(tr("Independent runs per algorithm (seeds seed, seed + 1, ...); the thesis "
                       "averages over 5."));
  iterations_ = new QSpinBox(this);
  iterations_->setRange(0, 1000000);
  iterations_->setSpecialValueText(tr("as in the preset"));
  iterations_->setToolTip(tr("Iterations per run; fewer make a quick classroom comparison."));
  start_ = new QPushButton(tr("Start"), this);
  stop_ = new QPushButton(tr("Stop"), this);
  export_ = new QPushButton(tr("Export…"), this);
  figures_ = new QToolButton(this);
  figures_->setText(tr("Figures"));
  figures_->setToolTip(tr("Make one of the thesis' figures from this group, with these runs "
                          "and iterations"));
  figures_->setPopupMode(QToolButton::InstantPopup);
  figures_->setMenu(new QMenu(figures_));
  progress_ = new QProgressBar(this);
  status_ = new QLabel(this);

  auto* controls = new QFormLayout;
  controls->addRow(tr("Group:"), group_);
  controls->addRow(tr("Runs:"), runs_);
  controls->addRow(tr("Iterations:"), iterations_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(start_);
  buttons->addWidget(stop_);
  buttons->addWidget(export_);
  buttons->addWidget(figures_);
  buttons->addWidget(progress_, 1);

  curves_ = new bps::widgets::ReturnCurvePlot(this);
  curves_->SetTitle(tr("Return per iteration (mean ± one standard deviation over runs)"));
  curves_->SetAxisTitles(tr("iteration"), tr("return R"));
  table_ = new QTableWidget(this);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  auto* splitter = new QSplitter(Qt::Vertical, this);
  splitter->addWidget(curves_);
  splitter->addWidget(table_);
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 1);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(controls);
  layout->addLayout(buttons);
  layout->addWidget(splitter, 1);
  layout->addWidget(status_);

  connect(start_, &QPushButton::clicked, this, &CompareWindow::StartComparison);
  connect(stop_, &QPushButton::clicked, this, &CompareWindow::StopComparison);
  connect(export_, &QPushButton::clicked, this, [this] {
    const QString directory =
        QFileDialog::getExistingDirectory(this, tr("Export the comparison to a folder"));
    if (directory.isEmpty()) return;
    QString error;
    if (!ExportTo(directory, &error)) {
      QMessageBox::warning(this, tr("Export failed"), error);
    } else {
      status_->setText(tr("Exported to %1").arg(directory));
    }
  });
  connect(&worker_, &CompareWorker::progress, this, [this](long long done, long long total) {
    // Scaled to the progress bar's int range.
    progress_->setRange(0, 1000);
    progress_->setValue(total > 0 ? static_cast<int>(1000 * done / total) : 0);
  });
  connect(&worker_, &CompareWorker::runFinished, this, &CompareWindow::OnRunFinished);
  connect(&worker_, &CompareWorker::finished, this, &CompareWindow::OnFinished);
  connect(&worker_, &CompareWorker::failed, this, [this](const QString& message) {
    status_->setText(tr("Error: %1").arg(message));
    UpdateButtons();
  });
  connect(group_, &QComboBox::currentIndexChanged, this, &CompareWindow::UpdateFiguresMenu);
  resize(1000, 750);
  UpdateFiguresMenu();
  UpdateButtons();
}

void CompareWindow::UpdateFiguresMenu() {
  QMenu* menu = figures_->menu();
  menu->clear();
  for (const bps::FigureSpec* spec : bps::FiguresOfGroup(group_->currentText().toStdString())) {
    const QString id = QString::fromStdString(spec->id);
    QAction* action = menu->addAction(FigureWindow::EntryText(*spec));
    action->setData(id);
    connect(action, &QAction::triggered, this,
            [this, id] { emit figureRequested(id, runs_->value(), IterationFraction()); });
  }
  figures_->setEnabled(!menu->isEmpty());
}

double CompareWindow::IterationFraction() const {
  const int iterations = iterations_->value();
  if (iterations <= 0) return 1.0;
  int longest = 0;
  for (const std::string& name : bps::PresetsInGroup(group_->currentText().toStdString())) {
    const std::optional<std::string> json = bps::PresetJson(name);
    if (json) longest = std::max(longest, bps::ParseExperiment(*json).algorithm.iterations());
  }
  if (longest <= 0) return 1.0;
  return std::min(1.0, static_cast<double>(iterations) / longest);
}

bool CompareWindow::SelectGroup(const QString& group) {
  const int index = group_->findText(group);
  if (index < 0) return false;
  group_->setCurrentIndex(index);
  return true;
}

void CompareWindow::SetRuns(int runs) { runs_->setValue(runs); }
void CompareWindow::SetIterations(int iterations) { iterations_->setValue(iterations); }
bool CompareWindow::running() const { return worker_.running(); }

void CompareWindow::StartComparison() {
  if (worker_.running()) return;
  entries_.clear();
  results_.clear();
  std::vector<bps::Experiment> experiments;
  for (const std::string& name : bps::PresetsInGroup(group_->currentText().toStdString())) {
    experiments.push_back(bps::ParseExperiment(*bps::PresetJson(name)));
  }
  const bool started = worker_.Start(experiments, runs_->value(), iterations_->value());
  if (started) entries_ = worker_.plan().entries;
  RefreshCurves();
  RefreshTable();
  if (started) {
    status_->setText(tr("Running %1 algorithms × %2 runs…").arg(entries_.size()).arg(runs_->value()));
  }
  UpdateButtons();
}

void CompareWindow::StopComparison() { worker_.Stop(); }

void CompareWindow::OnRunFinished(const CompareRunResult& result) {
  results_.push_back(result);
  RefreshCurves();
  RefreshTable();
}

void CompareWindow::OnFinished(bool stopped) {
  status_->setText(stopped ? tr("Stopped after %1 runs.").arg(results_.size())
                           : tr("Done: %1 runs.").arg(results_.size()));
  UpdateButtons();
  emit comparisonFinished(stopped);
}

void CompareWindow::RefreshCurves() {
  std::vector<bps::widgets::CurveRuns> curves(entries_.size());
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    curves[i].name = QString::fromStdString(entries_[i].experiment.algorithm.type());
  }
  for (const CompareRunResult& result : results_) {
    if (result.return_curve.empty()) continue;
    bps::widgets::CurveRuns& curve = curves.at(result.run.entry);
    curve.first_iteration = result.run.curve_first_iteration;
    curve.runs.push_back(result.return_curve);
  }
  std::vector<bps::widgets::CurveRuns> shown;
  for (auto& curve : curves) {
    if (!curve.runs.empty()) shown.push_back(std::move(curve));
  }
  curves_->SetComparison(shown);
}

void CompareWindow::RefreshTable() {
  // One core row per entry, from the runs finished so far.
  std::vector<std::vector<bps::CompareRun>> runs(entries_.size());
  for (const CompareRunResult& result : results_) runs.at(result.run.entry).push_back(result.run);
  std::vector<bps::CompareRow> rows;
  QStringList figure_names;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    rows.push_back(bps::SummarizeRuns(entries_[i], runs[i]));
    if (figure_names.isEmpty()) {
      for (const std::string& name : rows.back().figure_names) {
        figure_names.append(QString::fromStdString(name));
      }
    }
  }
  // Columns: algorithm, preset, one per reported figure (the last is the total), balanced,
  // the balance rate from 100 starts, the reference. The cart-pole's figures on the thesis' scale (table 5.3: the sum over steps
  // without dt); the pantograph's as IAE = sum |e| dt in mm s (table 5.5).
  // A plant that tracks a planar path reports its errors in mm (its figures are m s in SI).
  const bool pantograph =
      !entries_.empty() &&
      bps::ExperimentModel(entries_.front().experiment).plant().task().tracking.has_value();
  QStringList headers{tr("algorithm"), tr("preset")};
  for (const QString& name : figure_names) {
    headers.append(pantograph ? tr("IAE %1 (mm·s)").arg(name) : tr("IAE %1 (Σ|x|)").arg(name));
  }
  headers.append({tr("balanced"), tr("100 starts"), tr("thesis")});
  table_->clear();
  table_->setColumnCount(headers.size());
  table_->setHorizontalHeaderLabels(headers);
  table_->setRowCount(static_cast<int>(rows.size()));
  for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
    const bps::CompareRow& row = rows[r];
    int column = 0;
    table_->setItem(r, column++, new QTableWidgetItem(QString::fromStdString(row.algorithm)));
    table_->setItem(r, column++, new QTableWidgetItem(QString::fromStdString(row.name)));
    for (int k = 0; k < figure_names.size(); ++k) {
      const bool has = k < static_cast<int>(row.iae.size());
      const bps::MeanSd moments = !has ? bps::MeanSd{} : pantograph ? row.iae[k] : row.step_sum[k];
      table_->setItem(r, column++,
                      new QTableWidgetItem(FormatMeanSd(moments, pantograph ? 1000.0 : 1.0)));
    }
    table_->setItem(r, column++,
                    new QTableWidgetItem(tr("%1 of %2").arg(row.balanced).arg(row.runs)));
    auto* starts = new QTableWidgetItem(
        std::isnan(row.mean_balance_rate)
            ? QStringLiteral("–")
            : QStringLiteral("%1 %").arg(100.0 * row.mean_balance_rate, 0, 'f', 0));
    starts->setToolTip(tr("The share of 100 noise-free test runs of each run's answer, from "
                          "random starts of the plant's initial distribution, that balanced; "
                          "the mean over the runs."));
    table_->setItem(r, column++, starts);
    table_->setItem(r, column++, new QTableWidgetItem(QString::fromStdString(row.reference)));
  }
}

bool CompareWindow::ExportTo(const QString& directory, QString* error) const {
  if (!QDir().mkpath(directory)) {
    *error = tr("cannot create the folder %1").arg(directory);
    return false;
  }
  const QDir dir(directory);
  for (const QString& format : bps::widgets::ExportFormats()) {
    if (!bps::widgets::ExportChart(curves_, dir.filePath(QStringLiteral("compare_curves.") + format),
                                   error)) {
      return false;
    }
  }
  // The table as shown, and every run's curve (one column per experiment and run).
  QStringList header;
  for (int column = 0; column < table_->columnCount(); ++column) {
    header.append(table_->horizontalHeaderItem(column)->text());
  }
  std::vector<QStringList> rows;
  for (int row = 0; row < table_->rowCount(); ++row) {
    QStringList fields;
    for (int column = 0; column < table_->columnCount(); ++column) {
      const QTableWidgetItem* item = table_->item(row, column);
      fields.append(item != nullptr ? item->text() : QString());
    }
    rows.push_back(fields);
  }
  if (!bps::widgets::WriteCsvTable(dir.filePath(QStringLiteral("compare_table.csv")), header, rows,
                                   error)) {
    return false;
  }
  std::vector<bps::widgets::NamedCurve> curves;
  for (const CompareRunResult& result : results_) {
    curves.push_back({QStringLiteral("%1_run%2_return")
                          .arg(QString::fromStdString(entries_.at(result.run.entry).name))
                          .arg(result.run.run),
                      result.return_curve, result.run.curve_first_iteration});
  }
  return bps::widgets::WriteCurvesCsv(dir.filePath(QStringLiteral("compare_curves.csv")),
                                      QStringLiteral("iteration"), curves, error);
}

void CompareWindow::UpdateButtons() {
  const bool busy = worker_.running();
  start_->setEnabled(!busy && group_->count() > 0);
  stop_->setEnabled(busy);
  group_->setEnabled(!busy);
  runs_->setEnabled(!busy);
  iterations_->setEnabled(!busy);
  export_->setEnabled(!results_.empty());
}

}  // namespace bps::workbench
