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

  bps::widgets::ReturnCurvePlot* curve_plot() const { return curves_; }
  QTableWidget* table() const { return table_; }
  /// Finished runs so far, in arrival order.
  const std::vector<CompareRunResult>& results() const { return results_; }

 signals:
  void comparisonFinished(bool stopped);

 private:
  void OnRunFinished(const CompareRunResult& result);
  void OnFinished(bool stopped);
  void RefreshCurves();
  void RefreshTable();
  void UpdateButtons();

  CompareWorker worker_;
  std::vector<bps::CompareEntry> entries_;  // the plan's, in its (table 5.3) order
  std::vector<CompareRunResult> results_;
  QComboBox* group_ = nullptr;
  QSpinBox* runs_ = nullptr;
  QSpinBox* iterations_ = nullptr;
  QPushButton* start_ = nullptr;
  QPushButton* stop_ = nullptr;
  QPushButton* export_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  bps::widgets::ReturnCurvePlot* curves_ = nullptr;
  QTableWidget* table_ = nullptr;
};

}  // namespace bps::workbench
