#pragma once
/// The Compare window: several algorithms on one plant and reward side by side (thesis figures
/// 5.8 and 5.12 and table 5.3). The user picks a comparison group (the presets sharing a
/// "groups" entry, as `bps compare GROUP`), the number of runs and optionally fewer iterations;
/// the return curves overlay (mean +- one sd over runs) and the table gives each algorithm's
/// test-run IAE beside the experiment's reference figure. The comparison itself (plan, runs,
/// scores, table rows) is core/compare's, run by CompareWorker; this window only shows it.

#include <vector>

#include <QWidget>

#include "compare/compare_plan.h"
#include "compare_worker.h"

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QToolButton;

namespace bps::widgets {
class ReturnCurvePlot;
}

namespace bps::workbench {

class CompareWindow : public QWidget {
  Q_OBJECT

 public:
  explicit CompareWindow(QWidget* parent = nullptr);

  /// Selects `group` (a name from PresetGroups()); false if unknown.
  bool SelectGroup(const QString& group);
  void SetRuns(int runs);
  /// 0 = each preset's own count.
  void SetIterations(int iterations);
  /// Starts the comparison of the selected group.
  void StartComparison();
  void StopComparison();
  bool running() const;

  /// Writes the curves plot (PNG, SVG, PDF) and the table and curves (CSV) into `directory`.
  bool ExportTo(const QString& directory, QString* error) const;

  /// The Figures button: its menu lists the thesis figures of the selected group
  /// (FiguresOfGroup), each action's data the figure's id.
  QToolButton* figures_button() const { return figures_; }
  /// The iteration fraction a figure made from this window's settings runs: 1 for "as in the
  /// preset", else the iterations over the group's largest preset count (at most 1), so that
  /// the figure keeps the thesis' equal load at about the comparison's length.
  double IterationFraction() const;

  bps::widgets::ReturnCurvePlot* curve_plot() const { return curves_; }
  QTableWidget* table() const { return table_; }
  /// Finished runs so far, in arrival order.
  const std::vector<CompareRunResult>& results() const { return results_; }

 signals:
  void comparisonFinished(bool stopped);
  /// The user chose a figure from the Figures button: make `id` with these runs and fraction.
  void figureRequested(const QString& id, int runs, double iteration_fraction);

 private:
  void OnRunFinished(const CompareRunResult& result);
  void OnFinished(bool stopped);
  void RefreshCurves();
  void RefreshTable();
  void UpdateButtons();
  void UpdateFiguresMenu();

  CompareWorker worker_;
  std::vector<bps::CompareEntry> entries_;  // the plan's, in its (table 5.3) order
  std::vector<CompareRunResult> results_;
  QComboBox* group_ = nullptr;
  QSpinBox* runs_ = nullptr;
  QSpinBox* iterations_ = nullptr;
  QPushButton* start_ = nullptr;
  QPushButton* stop_ = nullptr;
  QPushButton* export_ = nullptr;
  QToolButton* figures_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  bps::widgets::ReturnCurvePlot* curves_ = nullptr;
  QTableWidget* table_ = nullptr;
};

}  // namespace bps::workbench
