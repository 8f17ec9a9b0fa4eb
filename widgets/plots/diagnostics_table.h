#pragma once
/// The convergence diagnostics of a run as a table (issue 12, point 4): one row per parameter
/// with R-hat, bulk ESS, tail ESS, MCSE of the mean, mean and sd, as ArviZ's summary shows
/// them; a cell that warns (R-hat above the threshold, a bulk ESS below the per-chain minimum
/// times the chains) is red, and a line above the table counts them ("3 parameters with
/// R-hat > 1.01"). The caller computes the figures (a thread of its own for a live run).

#include <vector>

#include <QString>
#include <QStringList>
#include <QWidget>

#include "samplers/diagnostics/convergence.h"

class QLabel;
class QTableWidget;

namespace bps::widgets {

class DiagnosticsTable : public QWidget {
  Q_OBJECT

 public:
  explicit DiagnosticsTable(QWidget* parent = nullptr);

  /// The thresholds the cells are marked by (defaults: Stan's 1.01 and 100 per chain).
  void SetThresholds(double rhat, double ess_per_chain);
  /// One row per name; parameters[k] are names[k]'s figures, from `chains` chains of
  /// `draws_per_chain` post-burn-in draws each. `status` ends the summary line (e.g. the
  /// iteration it is of and the time it took). Fewer parameters than names: the rest blank.
  void SetDiagnostics(const QStringList& names,
                      const std::vector<bps::ParameterDiagnostics>& parameters, int chains,
                      int draws_per_chain, const QString& status = QString());
  /// Empties the table (a new run), keeping the names.
  void Clear(const QStringList& names);

  /// Marked cells: R-hat's and bulk ESS's (for tests and the summary).
  int rhat_warnings() const { return rhat_warnings_; }
  int ess_warnings() const { return ess_warnings_; }
  QTableWidget* table() const { return table_; }
  /// The warnings line (red while there are any).
  QLabel* summary() const { return summary_; }
  /// The line under it: chains, draws and the caller's status.
  QLabel* status() const { return status_; }
  /// The table as CSV: a header "parameter,rhat,ess_bulk,ess_tail,mcse_mean,mean,sd,
  /// rhat_warning,ess_warning", one line per parameter, numbers with 17 significant digits
  /// (NaN as "nan"), warnings 0 or 1.
  QString ToCsv() const;

  /// The columns, in order.
  enum Column { kRhat = 0, kEssBulk, kEssTail, kMcse, kMean, kSd, kColumns };

 private:
  QLabel* summary_ = nullptr;
  QLabel* status_ = nullptr;
  QTableWidget* table_ = nullptr;
  QStringList names_;
  std::vector<bps::ParameterDiagnostics> parameters_;
  std::vector<bool> rhat_marked_;
  std::vector<bool> ess_marked_;
  double rhat_threshold_ = 1.01;
  double ess_per_chain_ = 100.0;
  int rhat_warnings_ = 0;
  int ess_warnings_ = 0;
};

}  // namespace bps::widgets
