#include "export/csv_table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include <QCoreApplication>

#include "export/signal_units.h"

namespace bps::widgets {
namespace {

// The translation context of this file's messages (lupdate reads CsvTable::tr calls).
struct CsvTable {
  Q_DECLARE_TR_FUNCTIONS(CsvTable)
};

void SetError(QString* error, const QString& message) {
  if (error) *error = message;
}

}  // namespace

QString CsvField(const QString& text) {
  const bool needs_quotes =
      text.contains(u',') || text.contains(u'"') || text.contains(u'\r') || text.contains(u'\n');
  if (!needs_quotes) return text;
  QString quoted = text;
  quoted.replace(QStringLiteral("\""), QStringLiteral("\"\""));
  return u'"' + quoted + u'"';
}

QString CsvNumber(double value) {
  if (std::isnan(value)) return QStringLiteral("nan");
  if (std::isinf(value)) return value > 0 ? QStringLiteral("inf") : QStringLiteral("-inf");
  char buffer[32];  // the shortest form of a double has at most 24 characters
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return QString::fromLatin1(buffer, static_cast<int>(result.ptr - buffer));
}

CsvWriter::CsvWriter(const QString& path) : file_(path), path_(path) {}

bool CsvWriter::Open(QString* error) {
  if (file_.open(QIODevice::WriteOnly)) return true;
  SetError(error, CsvTable::tr("Cannot write \"%1\": %2").arg(path_, file_.errorString()));
  return false;
}

void CsvWriter::WriteRow(const QStringList& fields) {
  QString line;
  for (int i = 0; i < fields.size(); ++i) {
    if (i > 0) line += u',';
    line += CsvField(fields[i]);
  }
  line += QStringLiteral("\r\n");
  file_.write(line.toUtf8());
}

bool CsvWriter::Commit(QString* error) {
  if (file_.commit()) return true;
  SetError(error, CsvTable::tr("Cannot write \"%1\": %2").arg(path_, file_.errorString()));
  return false;
}

std::vector<QStringList> ParseCsv(const QByteArray& bytes, bool* ok) {
  if (ok) *ok = true;
  const QString text = QString::fromUtf8(bytes);
  std::vector<QStringList> rows;
  QStringList row;
  QString field;
  bool quoted = false;      // inside a quoted field
  bool was_quoted = false;  // the current field was quoted and is closed
  bool row_open = false;
  const auto end_field = [&] {
    row.append(field);
    field.clear();
    was_quoted = false;
  };
  for (qsizetype i = 0; i < text.size(); ++i) {
    const QChar c = text[i];
    if (quoted) {
      if (c != u'"') {
        field += c;
      } else if (i + 1 < text.size() && text[i + 1] == u'"') {
        field += c;  // a doubled quote
        ++i;
      } else {
        quoted = false;
        was_quoted = true;
      }
      continue;
    }
    if (c == u',') {
      end_field();
      row_open = true;
    } else if (c == u'\r' || c == u'\n') {
      if (c == u'\r' && i + 1 < text.size() && text[i + 1] == u'\n') ++i;
      end_field();
      rows.push_back(row);
      row.clear();
      row_open = false;
    } else if (c == u'"' && field.isEmpty() && !was_quoted) {
      quoted = true;
      row_open = true;
    } else {
      if (was_quoted && ok) *ok = false;  // text after a closing quote
      field += c;
      row_open = true;
    }
  }
  if (quoted && ok) *ok = false;
  if (row_open || !field.isEmpty() || was_quoted) {
    end_field();
    rows.push_back(row);
  }
  return rows;
}

bool WriteCsvTable(const QString& path, const QStringList& header,
                   const std::vector<QStringList>& rows, QString* error) {
  CsvWriter writer(path);
  if (!writer.Open(error)) return false;
  writer.WriteRow(header);
  for (const QStringList& row : rows) writer.WriteRow(row);
  return writer.Commit(error);
}

bool WriteSamplesCsv(const QString& path, const SampleTable& table, QString* error) {
  const std::size_t rows = table.iterations.size();
  const std::size_t dimension = static_cast<std::size_t>(table.parameter_names.size());
  if (table.theta.size() != rows * dimension || table.objective.size() != rows ||
      (!table.accepted.empty() && table.accepted.size() != rows) ||
      (!table.scale.empty() && table.scale.size() != rows) ||
      (!table.chains.empty() && table.chains.size() != rows)) {
    SetError(error, CsvTable::tr("The sample table's columns have different lengths."));
    return false;
  }
  CsvWriter writer(path);
  if (!writer.Open(error)) return false;
  QStringList header{QStringLiteral("iteration")};
  header += table.parameter_names;
  header.append(table.objective_name);
  if (!table.accepted.empty()) header.append(QStringLiteral("accepted"));
  if (!table.scale.empty()) header.append(QStringLiteral("scale"));
  if (!table.chains.empty()) header.append(QStringLiteral("chain"));
  writer.WriteRow(header);
  QStringList fields;
  for (std::size_t i = 0; i < rows; ++i) {
    fields.clear();
    fields.append(QString::number(table.iterations[i]));
    for (std::size_t k = 0; k < dimension; ++k)
      fields.append(CsvNumber(table.theta[i * dimension + k]));
    fields.append(CsvNumber(table.objective[i]));
    if (!table.accepted.empty())
      fields.append(table.accepted[i] ? QStringLiteral("1") : QStringLiteral("0"));
    if (!table.scale.empty()) fields.append(CsvNumber(table.scale[i]));
    if (!table.chains.empty()) fields.append(QString::number(table.chains[i]));
    writer.WriteRow(fields);
  }
  return writer.Commit(error);
}

bool WriteSamplesCsv(const QString& path, const QStringList& parameter_names,
                     const std::vector<bps::ChainSample>& samples, QString* error) {
  SampleTable table;
  table.parameter_names = parameter_names;
  const std::size_t dimension = static_cast<std::size_t>(parameter_names.size());
  for (const bps::ChainSample& sample : samples) {
    if (static_cast<std::size_t>(sample.theta.size()) != dimension) {
      SetError(error, CsvTable::tr("A sample has %1 parameters, the header %2.")
                          .arg(sample.theta.size())
                          .arg(dimension));
      return false;
    }
    table.iterations.push_back(sample.iteration);
    for (std::size_t k = 0; k < dimension; ++k)
      table.theta.push_back(sample.theta[static_cast<Eigen::Index>(k)]);
    table.objective.push_back(sample.log_j_hat);
    table.accepted.push_back(sample.accepted);
  }
  return WriteSamplesCsv(path, table, error);
}

bool WriteCurvesCsv(const QString& path, const QString& x_name,
                    const std::vector<NamedCurve>& curves, QString* error) {
  int first = std::numeric_limits<int>::max();
  int last = std::numeric_limits<int>::min();
  for (const NamedCurve& curve : curves) {
    if (curve.values.empty()) continue;
    first = std::min(first, curve.first_iteration);
    last = std::max(last, curve.first_iteration + static_cast<int>(curve.values.size()) - 1);
  }
  CsvWriter writer(path);
  if (!writer.Open(error)) return false;
  QStringList header{x_name};
  for (const NamedCurve& curve : curves) header.append(curve.name);
  writer.WriteRow(header);
  QStringList fields;
  for (int iteration = first; iteration <= last; ++iteration) {
    fields.clear();
    fields.append(QString::number(iteration));
    for (const NamedCurve& curve : curves) {
      const int i = iteration - curve.first_iteration;
      const bool has = i >= 0 && i < static_cast<int>(curve.values.size());
      fields.append(has ? CsvNumber(curve.values[static_cast<std::size_t>(i)]) : QString());
    }
    writer.WriteRow(fields);
  }
  return writer.Commit(error);
}

namespace {

// The time response with each column named by the signal and its unit.
bool WriteTrajectoryColumns(const QString& path, const bps::Trajectory& trajectory,
                            const QStringList& state_names, const QStringList& state_units,
                            const QStringList& action_names, const QStringList& action_units,
                            QString* error) {
  const int steps = trajectory.steps();
  const int ds = trajectory.state_dim;
  const int da = trajectory.action_dim;
  if (state_names.size() != ds || action_names.size() != da ||
      trajectory.states.size() != static_cast<std::size_t>(steps) * ds ||
      trajectory.actions.size() != static_cast<std::size_t>(steps) * da) {
    SetError(error, CsvTable::tr("The trajectory does not match its state and action names."));
    return false;
  }
  CsvWriter writer(path);
  if (!writer.Open(error)) return false;
  QStringList header{UnitColumnName(QStringLiteral("t"), QStringLiteral("s"))};
  for (int k = 0; k < ds; ++k) header.append(UnitColumnName(state_names[k], state_units.value(k)));
  for (int j = 0; j < da; ++j) {
    header.append(UnitColumnName(action_names[j], action_units.value(j)));
  }
  header.append(QStringLiteral("reward"));
  writer.WriteRow(header);
  QStringList fields;
  for (int i = 0; i < steps; ++i) {
    fields.clear();
    fields.append(CsvNumber(i * trajectory.dt));
    for (int k = 0; k < ds; ++k)
      fields.append(CsvNumber(trajectory.states[static_cast<std::size_t>(i) * ds + k]));
    for (int j = 0; j < da; ++j)
      fields.append(CsvNumber(trajectory.actions[static_cast<std::size_t>(i) * da + j]));
    fields.append(CsvNumber(trajectory.rewards[static_cast<std::size_t>(i)]));
    writer.WriteRow(fields);
  }
  return writer.Commit(error);
}

QStringList UnitsByName(const QStringList& names) {
  QStringList units;
  for (const QString& name : names) units.append(SignalUnit(name));
  return units;
}

QStringList Names(const std::vector<bps::SignalInfo>& infos) {
  QStringList names;
  for (const bps::SignalInfo& signal : infos) names.append(QString::fromStdString(signal.name));
  return names;
}

QStringList Units(const std::vector<bps::SignalInfo>& infos) {
  QStringList units;
  for (const bps::SignalInfo& signal : infos) units.append(QString::fromStdString(signal.unit));
  return units;
}

}  // namespace

bool WriteTrajectoryCsv(const QString& path, const bps::Trajectory& trajectory,
                        const QStringList& state_names, const QStringList& action_names,
                        QString* error) {
  return WriteTrajectoryColumns(path, trajectory, state_names, UnitsByName(state_names),
                                action_names, UnitsByName(action_names), error);
}

bool WriteTrajectoryCsv(const QString& path, const bps::Trajectory& trajectory,
                        const bps::Plant& plant, QString* error) {
  const std::vector<bps::SignalInfo> states = plant.StateSignals();
  const std::vector<bps::SignalInfo> actions = plant.ActionSignals();
  return WriteTrajectoryColumns(path, trajectory, Names(states), Units(states), Names(actions),
                                Units(actions), error);
}

}  // namespace bps::widgets
