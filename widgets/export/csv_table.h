#pragma once
/// CSV files of a run (issue 5, item 6), RFC 4180: UTF-8, a header row, fields separated by
/// commas, rows ended by CRLF, a field quoted when it holds a comma, a double quote, CR or LF
/// (a quote inside doubled). Numbers are written as the shortest decimal that reads back to the
/// same double, so nothing is lost (full double precision); NaN and infinities as "nan", "inf",
/// "-inf" (what std::strtod and numpy read). Files are written atomically (QSaveFile): a reader
/// never sees half a file, and a failed write leaves the old file in place.

#include <vector>

#include <QByteArray>
#include <QSaveFile>
#include <QString>
#include <QStringList>

#include "rollout/episode.h"
#include "rollout/plant.h"
#include "samplers/metropolis_hastings.h"

namespace bps::widgets {

/// The field as written: quoted and with inner quotes doubled when needed.
QString CsvField(const QString& text);
/// The shortest round-trip decimal of `value` (std::to_chars), e.g. 0.1 -> "0.1".
QString CsvNumber(double value);

/// Streams rows into a file that appears only on Commit().
class CsvWriter {
 public:
  explicit CsvWriter(const QString& path);
  /// False, with a translated `*error`, when the file cannot be created.
  bool Open(QString* error);
  /// Writes one row; fields are escaped here (pass them raw).
  void WriteRow(const QStringList& fields);
  /// Replaces the target file with what was written; false with `*error` on failure.
  bool Commit(QString* error);

 private:
  QSaveFile file_;
  QString path_;
};

/// Rows of fields of RFC 4180 text (CRLF or bare LF line ends); the header is row 0. Sets
/// `*ok` to false on a malformed quote (a character after a closing quote, an open quote at
/// the end). Reads back what CsvWriter writes.
std::vector<QStringList> ParseCsv(const QByteArray& text, bool* ok = nullptr);

/// A header and rows, all already text.
bool WriteCsvTable(const QString& path, const QStringList& header,
                   const std::vector<QStringList>& rows, QString* error);

/// Samples of a run, one row per iteration: "iteration", the parameter names, the objective
/// (e.g. "log_J_hat" for MCMC, "average_return" for policy gradients) and, when `accepted` is
/// not empty, "accepted" (1 or 0), and when `scale` is not empty, "scale" (an adaptive MCMC run's
/// proposal scale, as `bps run` writes it). theta is row-major, iterations.size() x
/// parameter_names.size().
struct SampleTable {
  QStringList parameter_names;
  QString objective_name = QStringLiteral("log_J_hat");
  std::vector<int> iterations;
  std::vector<double> theta;
  std::vector<double> objective;
  std::vector<bool> accepted;  ///< empty: no "accepted" column
  std::vector<double> scale;   ///< empty: no "scale" column
  /// Each row's chain (from 0), the last column "chain" as `bps run` writes it; empty: none
  /// (a one-chain run's file keeps its layout).
  std::vector<int> chains;
};
bool WriteSamplesCsv(const QString& path, const SampleTable& table, QString* error);
/// The same for a Metropolis-Hastings / PMMH chain (objective log_J_hat, with "accepted").
bool WriteSamplesCsv(const QString& path, const QStringList& parameter_names,
                     const std::vector<bps::ChainSample>& samples, QString* error);

/// One named curve, values[i] at iteration first_iteration + i.
struct NamedCurve {
  QString name;
  std::vector<double> values;
  int first_iteration = 0;
};
/// Columns x_name ("iteration"), then one per curve; rows cover every iteration any curve has,
/// an empty field where a curve has no value. For compare mode pass "<name>_mean" and
/// "<name>_sd" curves (see ComputeCurveBand in plots/return_curve_plot.h).
bool WriteCurvesCsv(const QString& path, const QString& x_name,
                    const std::vector<NamedCurve>& curves, QString* error);

/// A trajectory: "t_s" (step i at t = i * dt), the states and actions with their units in the
/// column names (UnitColumnName: "phi_rad", "p_dot_m_per_s", "a_N"), then "reward".
bool WriteTrajectoryCsv(const QString& path, const bps::Trajectory& trajectory,
                        const QStringList& state_names, const QStringList& action_names,
                        QString* error);
/// The same with the plant's names and its own units (Plant::StateSignals, ActionSignals), e.g.
/// the pantograph's "a_x_m_per_s2" under computed torque and "a_x_N" under plain PD.
bool WriteTrajectoryCsv(const QString& path, const bps::Trajectory& trajectory,
                        const bps::Plant& plant, QString* error);

}  // namespace bps::widgets
