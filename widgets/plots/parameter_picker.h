#pragma once
/// Which parameters' traces and histograms are shown, for a policy with many gains (the
/// ballbot's 3 x 10 = 30): a button that opens a checkable list of the names (with "All" and
/// "None"), and "previous 4" / "next 4" buttons that page through the gains four at a time in
/// the policy's order. A run of d <= kShowAllUpTo parameters shows all of them and does not
/// need the picker (needed() is false); a larger one starts with the first kBlock (the thesis'
/// first four gains, K's first row: the tilt phi_x and its rate, phi_y and its rate).

#include <vector>

#include <QStringList>
#include <QWidget>

class QListWidget;
class QListWidgetItem;
class QToolButton;

namespace bps::widgets {

class ParameterPicker : public QWidget {
  Q_OBJECT

 public:
  static constexpr int kShowAllUpTo = 8;  ///< up to this many parameters, all are shown
  static constexpr int kBlock = 4;        ///< parameters per page of "previous" / "next"

  explicit ParameterPicker(QWidget* parent = nullptr);

  /// A new run's parameters: the selection starts as described above. Emits SelectionChanged.
  void SetParameters(const QStringList& names);
  /// selection()[k]: parameter k is shown. Sized like the names.
  const std::vector<bool>& selection() const { return selection_; }
  int selected_count() const;
  /// Shows exactly `selection` (entries past its end: hidden). Emits SelectionChanged.
  void SetSelection(const std::vector<bool>& selection);
  /// Shows parameters first .. first + kBlock - 1 (clipped to the names). Emits SelectionChanged.
  void ShowBlock(int first);
  /// The block after (before) the first shown parameter's, wrapping round at the ends.
  void ShowNextBlock();
  void ShowPreviousBlock();
  /// More parameters than kShowAllUpTo: worth offering.
  bool needed() const { return names_.size() > kShowAllUpTo; }

  QListWidget* list() const { return list_; }
  QToolButton* summary_button() const { return summary_; }

 signals:
  void SelectionChanged();

 private:
  void OnItemChanged(QListWidgetItem* item);
  void SyncList();
  void UpdateSummary();
  int FirstSelected() const;

  QStringList names_;
  std::vector<bool> selection_;
  QListWidget* list_ = nullptr;
  QToolButton* summary_ = nullptr;
  QToolButton* previous_ = nullptr;
  QToolButton* next_ = nullptr;
};

}  // namespace bps::widgets
