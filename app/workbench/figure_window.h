#pragma once
/// The Figures window (issue 14): makes one of the thesis' figures (figures/figure_catalog.h)
/// as the thesis printed it. The user picks the figure, the runs per algorithm (the thesis'
/// 5 where it draws sd bands) and a quick-look fraction of the iterations (1/10, 1/100 keep
/// the algorithms' equal load), presses Make, watches the rollouts and the time left, and
/// exports the figure as PNG, SVG, PDF and its numbers as CSV. The running is FigureWorker's
/// and the drawing FigureView's; this window only connects them.

#include <QElapsedTimer>
#include <QWidget>

#include "figure_worker.h"
#include "figures/figure_data.h"

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QScrollArea;
class QSpinBox;

namespace bps::widgets {
class FigureView;
}

namespace bps::workbench {

class FigureWindow : public QWidget {
  Q_OBJECT

 public:
  explicit FigureWindow(QWidget* parent = nullptr);

  /// Selects the catalogue entry with this id or thesis number ("fig-5.8", "5.8", "5.27")
  /// and sets the runs to its default; false if there is none (the selection is kept).
  bool SelectFigure(const QString& id_or_number);
  /// The selected entry's id ("fig-5.8").
  QString selected_id() const;
  void SetRuns(int runs);
  int runs() const;
  /// The iteration fraction in (0, 1]: one of the quick-look choices, or a further entry
  /// ("0.25 of the iterations") for another value, e.g. the Compare window's.
  void SetFraction(double fraction);
  double fraction() const;

  /// Starts making the selected figure; false (the reason in the status line) if it cannot.
  bool Make();
  void StopMaking();
  bool running() const { return worker_.running(); }

  /// The last figure made (empty panels before the first).
  const bps::FigureData& figure() const { return figure_; }
  /// Writes ID.png, ID.svg, ID.pdf and ID.csv into `directory` (ExportFigure).
  bool ExportTo(const QString& directory, QString* error) const;

  bps::widgets::FigureView* view() const { return view_; }
  QComboBox* figure_box() const { return figure_box_; }
  QPushButton* make_button() const { return make_; }
  QPushButton* export_button() const { return export_; }
  QProgressBar* progress_bar() const { return progress_; }
  QLabel* status_label() const { return status_; }

  /// The menu text of a catalogue entry: "Fig. 5.8 – Convergence at equal load, interval
  /// reward", its title translated (context "FigureCatalog").
  static QString EntryText(const bps::FigureSpec& spec);
  /// The figures the thesis has that are not made, one line each with why (translated).
  static QStringList UnmadeLines();

 signals:
  /// The figure was made (`ok`) or stopped or failed (the status line says which).
  void figureFinished(bool ok);

 private:
  void OnFigureChosen(int index);
  void OnProgress(double fraction, long long done, long long total);
  void OnFinished(const bps::FigureData& figure);
  void OnEnded(const QString& message, bool ok);
  void ExportWithDialog();
  void UpdateButtons();
  const bps::FigureSpec* SelectedSpec() const;

  FigureWorker worker_;
  bps::FigureData figure_;
  QElapsedTimer clock_;  // since Make
  QComboBox* figure_box_ = nullptr;
  QSpinBox* runs_ = nullptr;
  QComboBox* fraction_ = nullptr;
  QPushButton* make_ = nullptr;
  QPushButton* stop_ = nullptr;
  QPushButton* export_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* description_ = nullptr;
  QLabel* status_ = nullptr;
  QScrollArea* scroll_ = nullptr;
  bps::widgets::FigureView* view_ = nullptr;
};

}  // namespace bps::workbench
