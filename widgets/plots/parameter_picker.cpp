#include "plots/parameter_picker.h"

#include <algorithm>

#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QPushButton>
#include <QSignalBlocker>
#include <QToolButton>
#include <QVBoxLayout>
#include <QWidgetAction>

namespace bps::widgets {

ParameterPicker::ParameterPicker(QWidget* parent) : QWidget(parent) {
  // The popup: All / None, then the checkable names. A QWidgetAction keeps the menu open while
  // the user ticks several names.
  auto* popup = new QWidget(this);
  auto* popup_layout = new QVBoxLayout(popup);
  popup_layout->setContentsMargins(6, 6, 6, 6);
  auto* buttons = new QHBoxLayout;
  auto* all = new QPushButton(tr("All"), popup);
  auto* none = new QPushButton(tr("None"), popup);
  buttons->addWidget(all);
  buttons->addWidget(none);
  buttons->addStretch(1);
  popup_layout->addLayout(buttons);
  list_ = new QListWidget(popup);
  list_->setMinimumSize(220, 320);
  popup_layout->addWidget(list_);
  auto* menu = new QMenu(this);
  auto* holder = new QWidgetAction(menu);
  holder->setDefaultWidget(popup);
  menu->addAction(holder);

  summary_ = new QToolButton(this);
  summary_->setMenu(menu);
  summary_->setPopupMode(QToolButton::InstantPopup);
  summary_->setToolButtonStyle(Qt::ToolButtonTextOnly);
  summary_->setToolTip(tr("Choose the parameters whose traces and histograms are shown"));
  previous_ = new QToolButton(this);
  previous_->setText(tr("◀ previous %1").arg(kBlock));
  previous_->setToolTip(tr("Show the %1 parameters before these").arg(kBlock));
  next_ = new QToolButton(this);
  next_->setText(tr("next %1 ▶").arg(kBlock));
  next_->setToolTip(tr("Show the next %1 parameters").arg(kBlock));

  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 0, 0, 0);
  row->addWidget(new QLabel(tr("Parameters shown:"), this));
  row->addWidget(summary_);
  row->addWidget(previous_);
  row->addWidget(next_);

  connect(list_, &QListWidget::itemChanged, this, &ParameterPicker::OnItemChanged);
  connect(all, &QPushButton::clicked, this,
          [this] { SetSelection(std::vector<bool>(names_.size(), true)); });
  connect(none, &QPushButton::clicked, this,
          [this] { SetSelection(std::vector<bool>(names_.size(), false)); });
  connect(previous_, &QToolButton::clicked, this, &ParameterPicker::ShowPreviousBlock);
  connect(next_, &QToolButton::clicked, this, &ParameterPicker::ShowNextBlock);
  SetParameters({});
}

void ParameterPicker::SetParameters(const QStringList& names) {
  names_ = names;
  {
    const QSignalBlocker blocker(list_);
    list_->clear();
    for (const QString& name : names_) {
      auto* item = new QListWidgetItem(name, list_);
      item->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled);
    }
  }
  if (needed()) {
    ShowBlock(0);
  } else {
    SetSelection(std::vector<bool>(names_.size(), true));
  }
}

int ParameterPicker::selected_count() const {
  return static_cast<int>(std::count(selection_.begin(), selection_.end(), true));
}

void ParameterPicker::SetSelection(const std::vector<bool>& selection) {
  selection_.assign(names_.size(), false);
  for (std::size_t k = 0; k < selection_.size() && k < selection.size(); ++k) {
    selection_[k] = selection[k];
  }
  SyncList();
  UpdateSummary();
  emit SelectionChanged();
}

void ParameterPicker::ShowBlock(int first) {
  std::vector<bool> block(names_.size(), false);
  const int n = static_cast<int>(names_.size());
  first = std::clamp(first, 0, std::max(n - 1, 0));
  for (int k = first; k < std::min(first + kBlock, n); ++k) block[k] = true;
  SetSelection(block);
}

int ParameterPicker::FirstSelected() const {
  const auto it = std::find(selection_.begin(), selection_.end(), true);
  return it == selection_.end() ? -1 : static_cast<int>(it - selection_.begin());
}

void ParameterPicker::ShowNextBlock() {
  const int n = static_cast<int>(names_.size());
  if (n == 0) return;
  const int first = FirstSelected();
  // From the block that holds the first shown parameter; none shown: the first block.
  const int next = first < 0 ? 0 : (first / kBlock + 1) * kBlock;
  ShowBlock(next >= n ? 0 : next);
}

void ParameterPicker::ShowPreviousBlock() {
  const int n = static_cast<int>(names_.size());
  if (n == 0) return;
  const int first = FirstSelected();
  const int last_block = (n - 1) / kBlock * kBlock;
  const int block = first < 0 ? 0 : first / kBlock * kBlock;
  // A selection that does not start on a block boundary steps back to its own block's start.
  const int previous = first >= 0 && first != block ? block : block - kBlock;
  ShowBlock(previous < 0 ? last_block : previous);
}

void ParameterPicker::OnItemChanged(QListWidgetItem* item) {
  const int index = list_->row(item);
  if (index < 0 || index >= static_cast<int>(selection_.size())) return;
  selection_[index] = item->checkState() == Qt::Checked;
  UpdateSummary();
  emit SelectionChanged();
}

void ParameterPicker::SyncList() {
  const QSignalBlocker blocker(list_);
  for (int k = 0; k < list_->count(); ++k) {
    list_->item(k)->setCheckState(selection_[k] ? Qt::Checked : Qt::Unchecked);
  }
}

void ParameterPicker::UpdateSummary() {
  QStringList shown;
  for (int k = 0; k < static_cast<int>(selection_.size()); ++k) {
    if (selection_[k]) shown.append(names_[k]);
  }
  const int count = static_cast<int>(shown.size());
  const int total = static_cast<int>(names_.size());
  // Up to three names fit on the button; more are counted.
  QString names = count <= 3 ? shown.join(QStringLiteral(", "))
                             : tr("%1, …, %2").arg(shown.front(), shown.back());
  if (count == 0) names = tr("none");
  summary_->setText(tr("%1 (%2 of %3)").arg(names).arg(count).arg(total));
  previous_->setEnabled(total > kBlock);
  next_->setEnabled(total > kBlock);
}

}  // namespace bps::widgets
