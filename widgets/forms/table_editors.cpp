#include "forms/table_editors.h"

#include <algorithm>
#include <string>

#include <QHeaderView>
#include <QJsonArray>
#include <QJsonObject>
#include <QLocale>
#include <QSignalBlocker>
#include <QTableWidget>

namespace bps::widgets {

namespace {

// Rows shown before the table scrolls (a 30-parameter Sigma_q scrolls; diag(10, 1, 1, 1) fits).
constexpr int kVisibleRows = 6;
constexpr int kColumnWidth = 64;

QTableWidget* MakeTable(int rows, int columns, QWidget* parent) {
  auto* table = new QTableWidget(rows, columns, parent);
  table->horizontalHeader()->setDefaultSectionSize(kColumnWidth);
  table->horizontalHeader()->setMinimumSectionSize(24);
  table->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  table->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
  return table;
}

// Height for min(rows, kVisibleRows) rows plus the header, so short tables take no extra space.
void FitHeight(QTableWidget* table) {
  const int rows = std::min(table->rowCount(), kVisibleRows);
  const int height = table->horizontalHeader()->sizeHint().height() +
                     rows * table->verticalHeader()->defaultSectionSize() +
                     2 * table->frameWidth();
  table->setFixedHeight(height);
}

QStringList Indices(int count) {
  QStringList labels;
  for (int i = 0; i < count; ++i) labels << QString::number(i);
  return labels;
}

QString FormatNumber(double value) {
  return QString::number(value, 'g', QLocale::FloatingPointShortest);
}

// A bound in its row's display unit; converted values at 12 digits (12 deg, not 12.000000000000002).
QString FormatScaled(double value, double scale) {
  return scale == 1.0 ? FormatNumber(value) : QLocale::c().toString(value * scale, 'g', 12);
}

void SetText(QTableWidget* table, int row, int column, const QString& text) {
  table->setItem(row, column, new QTableWidgetItem(text));
}

// The cell's number; false when the cell is empty or not a number.
bool CellNumber(const QTableWidget* table, int row, int column, double* value) {
  const QTableWidgetItem* item = table->item(row, column);
  bool ok = false;
  if (item != nullptr) *value = QLocale::c().toDouble(item->text().trimmed(), &ok);
  return ok;
}

QString CellText(const QTableWidget* table, int row, int column) {
  const QTableWidgetItem* item = table->item(row, column);
  return item == nullptr ? QString() : item->text().trimmed();
}

}  // namespace

MatrixEditor::MatrixEditor(const QString& path, const QString& tooltip, const QJsonValue& value,
                           bool symmetric, QWidget* parent)
    : OptionEditor(path, tooltip, parent), table_(nullptr), symmetric_(symmetric) {
  const QJsonArray rows = value.toArray();
  is_matrix_ = !rows.isEmpty() && rows.first().isArray();
  const int row_count = is_matrix_ ? static_cast<int>(rows.size()) : 1;
  int column_count = is_matrix_ ? 0 : static_cast<int>(rows.size());
  if (is_matrix_) {
    for (const QJsonValue& row : rows) {
      column_count = std::max(column_count, static_cast<int>(row.toArray().size()));
    }
  }
  table_ = MakeTable(row_count, column_count, this);
  table_->setHorizontalHeaderLabels(Indices(column_count));
  table_->setVerticalHeaderLabels(Indices(row_count));
  if (!is_matrix_) table_->verticalHeader()->hide();
  for (int i = 0; i < row_count; ++i) {
    const QJsonArray row = is_matrix_ ? rows[i].toArray() : rows;
    for (int j = 0; j < column_count; ++j) {
      SetText(table_, i, j, j < row.size() ? FormatNumber(row[j].toDouble()) : QString());
    }
  }
  FitHeight(table_);
  SetContent(table_, QString());
  connect(table_, &QTableWidget::cellChanged, this, &MatrixEditor::OnCellChanged);
}

void MatrixEditor::OnCellChanged(int row, int column) {
  if (symmetric_ && is_matrix_ && row != column && column < table_->rowCount() &&
      row < table_->columnCount()) {
    const QSignalBlocker blocker(table_);
    SetText(table_, column, row, CellText(table_, row, column));
  }
  emit edited();
}

void MatrixEditor::SetCell(int row, int column, double value) {
  table_->item(row, column)->setText(FormatNumber(value));  // emits cellChanged
}

std::optional<QJsonValue> MatrixEditor::Value(QString* problem) const {
  QJsonArray rows;
  for (int i = 0; i < table_->rowCount(); ++i) {
    QJsonArray row;
    for (int j = 0; j < table_->columnCount(); ++j) {
      double number = 0.0;
      if (!CellNumber(table_, i, j, &number)) {
        const QString index = is_matrix_ ? QStringLiteral("[%1][%2]").arg(i).arg(j)
                                         : QStringLiteral("[%1]").arg(j);
        *problem = tr("%1: not a number: '%2'").arg(index, CellText(table_, i, j));
        return std::nullopt;
      }
      row.append(number);
    }
    if (!is_matrix_) return QJsonValue(row);
    rows.append(row);
  }
  return QJsonValue(is_matrix_ ? rows : QJsonArray());
}

BoxEditor::BoxEditor(const QString& path, const QString& tooltip, const QJsonValue& value,
                     const QStringList& states, const QStringList& units, QWidget* parent)
    : OptionEditor(path, tooltip, parent),
      table_(nullptr),
      states_(states),
      stored_(value.toObject()) {
  for (auto it = stored_.begin(); it != stored_.end(); ++it) {
    if (!states_.contains(it.key())) states_ << it.key();
  }
  table_ = MakeTable(static_cast<int>(states_.size()), 2, this);
  table_->setHorizontalHeaderLabels({tr("lower"), tr("upper")});
  table_->horizontalHeader()->setDefaultSectionSize(2 * kColumnWidth);
  QStringList row_labels;
  for (qsizetype i = 0; i < states_.size(); ++i) {
    const DisplayUnit display =
        DisplayUnitFor(i < units.size() ? units[i].toStdString() : std::string());
    scales_ << display.scale;
    row_labels << (display.unit.isEmpty()
                       ? states_[i]
                       : QStringLiteral("%1 (%2)").arg(states_[i], display.unit));
    const QJsonArray bound = stored_.value(states_[i]).toArray();
    for (int j = 0; j < 2; ++j) {
      SetText(table_, static_cast<int>(i), j,
              j < bound.size() ? FormatScaled(bound[j].toDouble(), display.scale) : QString());
    }
  }
  table_->setVerticalHeaderLabels(row_labels);
  FitHeight(table_);
  SetContent(table_, QString());
  connect(table_, &QTableWidget::cellChanged, this, &OptionEditor::edited);
}

std::optional<QJsonValue> BoxEditor::Value(QString* problem) const {
  QJsonObject box;
  for (int i = 0; i < table_->rowCount(); ++i) {
    const QString lower = CellText(table_, i, 0);
    const QString upper = CellText(table_, i, 1);
    if (lower.isEmpty() && upper.isEmpty()) continue;  // no bound on this state
    const QJsonArray stored = stored_.value(states_[i]).toArray();
    double bounds[2] = {0.0, 0.0};
    for (int j = 0; j < 2; ++j) {
      if (j < stored.size() && CellText(table_, i, j) ==
                                   FormatScaled(stored[j].toDouble(), scales_[i])) {
        bounds[j] = stored[j].toDouble();  // untouched: exactly what was given
        continue;
      }
      if (!CellNumber(table_, i, j, &bounds[j])) {
        *problem = tr("%1: give both bounds as numbers or leave both empty, got '%2'")
                       .arg(states_[i], CellText(table_, i, j));
        return std::nullopt;
      }
      bounds[j] /= scales_[i];
    }
    box.insert(states_[i], QJsonArray{bounds[0], bounds[1]});
  }
  return QJsonValue(box);
}

}  // namespace bps::widgets
