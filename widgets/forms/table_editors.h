#pragma once
/// Compact table editors for the experiment form: vectors and matrices (theta, Q, Sigma_q) and
/// boxes, the maps of state name to [lower, upper] (reward.box). Cells hold C-locale numbers;
/// headers are the JSON indices (0-based, as in the check's messages "reward.Q[1][0]") or the
/// state names.

#include <QJsonObject>
#include <QList>
#include <QStringList>

#include "forms/option_editor.h"

class QTableWidget;

namespace bps::widgets {

/// An array of numbers (one row) or an array of rows. A symmetric matrix (a covariance, a
/// weight) mirrors an edit of (i, j) into (j, i), so that the user edits each pair once.
class MatrixEditor : public OptionEditor {
  Q_OBJECT

 public:
  MatrixEditor(const QString& path, const QString& tooltip, const QJsonValue& value,
               bool symmetric, QWidget* parent = nullptr);
  std::optional<QJsonValue> Value(QString* problem) const override;
  QTableWidget* table() const { return table_; }
  /// Sets cell (row, column) as the user would (mirrors, emits edited()); for a vector row 0.
  void SetCell(int row, int column, double value);

 private:
  void OnCellChanged(int row, int column);

  QTableWidget* table_;
  bool is_matrix_;
  bool symmetric_;
};

/// {"phi": [lower, upper], ...}: a row per state of the plant (`states`, with their SI `units`
/// beside the names, shown in display units: degrees for "rad") plus any other state the value
/// names; an empty row is no bound. Untouched cells give back the stored bounds exactly.
class BoxEditor : public OptionEditor {
  Q_OBJECT

 public:
  BoxEditor(const QString& path, const QString& tooltip, const QJsonValue& value,
            const QStringList& states, const QStringList& units, QWidget* parent = nullptr);
  std::optional<QJsonValue> Value(QString* problem) const override;
  QTableWidget* table() const { return table_; }
  /// The state of each row, in order.
  const QStringList& states() const { return states_; }

 private:
  QTableWidget* table_;
  QStringList states_;
  QList<double> scales_;  // shown per stored unit, per row
  QJsonObject stored_;    // the bounds given, in SI
};

}  // namespace bps::widgets
