#include "run_export.h"

#include <algorithm>
#include <cstdio>

#include <QDir>
#include <QFile>
#include <QImage>

#include "animation/animation_view.h"
#include "chain_rows.h"
#include "experiment/run/cmdstan_output.h"
#include "experiment/types/algorithms/pmmh_type.h"
#include "experiment/types/algorithms/smc_tempered_type.h"
#include "experiment_file.h"
#include "export/csv_table.h"
#include "export/plot_export.h"
#include "metrics/planar_path.h"
#include "qt_strings.h"
#include "plots/diagnostics_table.h"
#include "plots/smc_stage_table.h"
#include "plots/time_response_plot.h"
#include "results_view.h"
#include "run_diagnostics.h"

namespace bps::workbench {
namespace {

bool ExportSamples(const RunRows& rows, const RunInfo& info, const QString& path,
                   QString* error) {
  bps::widgets::SampleTable table;
  table.parameter_names = ToQStringList(info.parameter_names);
  table.objective_name = QString::fromStdString(info.objective_name);
  table.iterations = rows.iteration;
  const int dimension = static_cast<int>(rows.theta.size());
  table.theta.resize(static_cast<std::size_t>(rows.size()) * dimension);
  for (int i = 0; i < rows.size(); ++i) {
    for (int k = 0; k < dimension; ++k) {
      table.theta[static_cast<std::size_t>(i) * dimension + k] = rows.theta[k][i];
    }
  }
  table.objective = rows.objective;
  if (info.has_acceptance) table.accepted.assign(rows.accepted.begin(), rows.accepted.end());
  if (info.has_scale) table.scale = rows.scale;
  // Several chains: which row is whose (rows interleave iteration then chain).
  if (ChainCount(rows) > 1 && static_cast<int>(rows.chain.size()) == rows.size()) {
    table.chains = rows.chain;
  }
  if (!bps::widgets::WriteSamplesCsv(path, table, error)) return false;
  return true;
}

// A tempered SMC run's rows [first, end): iteration, theta, log_J_hat, stage, particle, weight
// (the record's normalised weight), as the CLI's samples.csv and populations.csv hold them.
bool ExportSmcRows(const RunRows& rows, const RunInfo& info, int first, int end,
                   const QString& path, QString* error) {
  using bps::widgets::CsvNumber;
  QStringList header{QStringLiteral("iteration")};
  header << ToQStringList(info.parameter_names) << QString::fromStdString(info.objective_name)
         << QStringLiteral("stage") << QStringLiteral("particle") << QStringLiteral("weight");
  const bool has_values = rows.values.size() >= bps::widgets::kSmcValueColumnCount;
  std::vector<QStringList> table;
  for (int i = std::max(first, 0); i < std::min(end, rows.size()); ++i) {
    QStringList row{QString::number(rows.iteration[i])};
    for (const std::vector<double>& column : rows.theta) row << CsvNumber(column[i]);
    row << CsvNumber(rows.objective[i]);
    for (int c : {bps::widgets::kSmcStage, bps::widgets::kSmcParticle, bps::widgets::kSmcWeight}) {
      row << (has_values ? CsvNumber(rows.values[static_cast<std::size_t>(c)][i]) : QString());
    }
    table.push_back(std::move(row));
  }
  return bps::widgets::WriteCsvTable(path, header, table, error);
}

// A tempered SMC run: samples.csv is the newest complete stage's population (at the end the
// weighted posterior sample), populations.csv every stage's, stages.csv one row per stage.
bool ExportSmc(const RunRows& rows, const RunInfo& info, int population, const QDir& dir,
               QString* error) {
  using bps::widgets::CsvNumber;
  const bps::widgets::SmcStageTable stages = bps::widgets::ReadSmcStages(rows.values);
  const int newest = stages.NewestComplete(population);
  const int first = newest >= 0 ? stages.first_row[static_cast<std::size_t>(newest)] : 0;
  const int end = newest >= 0 ? first + stages.rows[static_cast<std::size_t>(newest)] : 0;
  if (!ExportSmcRows(rows, info, first, end, dir.filePath(QStringLiteral("samples.csv")), error) ||
      !ExportSmcRows(rows, info, 0, rows.size(), dir.filePath(QStringLiteral("populations.csv")),
                     error)) {
    return false;
  }
  std::vector<QStringList> table;
  for (int s = 0; s < stages.size(); ++s) {
    const auto at = static_cast<std::size_t>(s);
    table.push_back({QString::number(stages.stage[at]), CsvNumber(stages.beta[at]),
                     CsvNumber(stages.ess[at]), CsvNumber(stages.acceptance[at]),
                     CsvNumber(stages.log_evidence[at]), QString::number(stages.rows[at])});
  }
  return bps::widgets::WriteCsvTable(
      dir.filePath(QStringLiteral("stages.csv")),
      {QStringLiteral("stage"), QStringLiteral("beta"), QStringLiteral("ess"),
       QStringLiteral("acceptance"), QStringLiteral("log_evidence"), QStringLiteral("records")},
      table, error);
}

// output_K.csv, the CmdStan files of an MCMC run (experiment/run/cmdstan_output.h), one per
// chain (the buffer's chain index; chain c is id c + 1), from the rows the buffer has: they
// carry no log prior (recomputed from the experiment's prior, as the sampler computes it) and
// no run time (the timing block says 0 s). Nothing to write for other algorithms or before the
// first draw.
bool ExportCmdStan(const bps::Experiment& experiment, const RunRows& rows, const RunInfo& info,
                   const QDir& dir, QString* error) {
  if (!info.has_acceptance || !experiment.algorithm.Holds<bps::PmmhSpec>()) return true;
  const bool has_chains = static_cast<int>(rows.chain.size()) == rows.size();
  std::vector<bps::CmdStanChain> chains;
  Eigen::VectorXd theta(static_cast<Eigen::Index>(rows.theta.size()));
  for (int i = 0; i < rows.size(); ++i) {
    if (rows.iteration[i] == 0) continue;  // the initial state, not a draw
    const int chain = has_chains ? std::max(rows.chain[i], 0) : 0;
    while (static_cast<int>(chains.size()) <= chain) {
      chains.push_back(bps::PmmhCmdStanChain(static_cast<int>(chains.size()) + 1,
                                             info.parameter_names, info.has_scale));
    }
    for (Eigen::Index k = 0; k < theta.size(); ++k) theta[k] = rows.theta[k][i];
    bps::AppendPmmhDraw(chains[chain], theta, rows.objective[i],
                        bps::PmmhLogPrior(experiment, theta), rows.accepted[i] != 0,
                        info.has_scale ? rows.scale[i] : 0.0);
  }
  for (const bps::CmdStanChain& chain : chains) {
    if (chain.draws() == 0) continue;
    const QString path = dir.filePath(QString::fromStdString(bps::CmdStanFileName(chain.id)));
    std::FILE* file = std::fopen(QFile::encodeName(path).constData(), "w");
    if (file == nullptr) {
      *error = QObject::tr("cannot write %1").arg(path);
      return false;
    }
    bps::WriteCmdStanCsv(file, bps::PmmhCmdStanConfig(experiment, 0.0), chain);
    if (std::fclose(file) != 0) {
      *error = QObject::tr("cannot write %1").arg(path);
      return false;
    }
  }
  return true;
}

bool ExportTestRun(const bps::Experiment& experiment, const RunBuffer& buffer, const QDir& dir,
                   QString* error) {
  const std::optional<TestRun> test_run = buffer.latest_test_run();
  if (!test_run) return true;  // nothing ran yet: no time response to write
  const bps::ExperimentModel model(experiment);
  // The plant's own names and units in the columns ("a_x_m_per_s2" under computed torque).
  if (!bps::widgets::WriteTrajectoryCsv(dir.filePath(QStringLiteral("time_response.csv")),
                                        test_run->trajectory, model.plant(), error)) {
    return false;
  }
  const bps::PlanarPath path = bps::ComputePlanarPath(model, test_run->trajectory);
  if (path.actual_xy.empty()) return true;
  std::vector<QStringList> rows;
  const bps::Trajectory& trajectory = test_run->trajectory;
  for (std::size_t i = 0; i < path.actual_xy.size() / 2; ++i) {
    rows.push_back({bps::widgets::CsvNumber(static_cast<double>(i) * trajectory.dt),
                    bps::widgets::CsvNumber(path.actual_xy[2 * i]),
                    bps::widgets::CsvNumber(path.actual_xy[2 * i + 1]),
                    bps::widgets::CsvNumber(path.reference_xy[2 * i]),
                    bps::widgets::CsvNumber(path.reference_xy[2 * i + 1])});
  }
  return bps::widgets::WriteCsvTable(dir.filePath(QStringLiteral("path.csv")),
                                     {QStringLiteral("t_s"), QStringLiteral("x_m"),
                                      QStringLiteral("y_m"), QStringLiteral("x_ref_m"),
                                      QStringLiteral("y_ref_m")},
                                     rows, error);
}

// diagnostics.csv is the table as shown (RefreshAllPages computed it from every row just
// before); autocorrelation.csv one row per lag: lag, then parameter_chain columns.
bool ExportDiagnostics(const ResultsView& results, const QStringList& names, const QDir& dir,
                       QString* error) {
  const QString table_path = dir.filePath(QStringLiteral("diagnostics.csv"));
  QFile table(table_path);
  if (!table.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
      table.write(results.diagnostics_table()->ToCsv().toUtf8()) < 0) {
    *error = QObject::tr("cannot write %1").arg(table_path);
    return false;
  }
  const RunDiagnostics& diagnostics = results.diagnostics();
  QStringList header{QStringLiteral("lag")};
  std::vector<const std::vector<double>*> columns;
  std::size_t lags = 0;
  for (std::size_t k = 0; k < diagnostics.autocorrelation.size(); ++k) {
    for (std::size_t c = 0; c < diagnostics.autocorrelation[k].size(); ++c) {
      const QString name = static_cast<qsizetype>(k) < names.size()
                               ? names[static_cast<qsizetype>(k)]
                               : QStringLiteral("theta_%1").arg(k);
      header << QStringLiteral("%1_chain%2").arg(name).arg(c + 1);
      columns.push_back(&diagnostics.autocorrelation[k][c]);
      lags = std::max(lags, diagnostics.autocorrelation[k][c].size());
    }
  }
  std::vector<QStringList> rows;
  for (std::size_t lag = 0; lag < lags; ++lag) {
    QStringList row{QString::number(lag)};
    for (const std::vector<double>* column : columns) {
      row << (lag < column->size() ? bps::widgets::CsvNumber((*column)[lag]) : QString());
    }
    rows.push_back(std::move(row));
  }
  return bps::widgets::WriteCsvTable(dir.filePath(QStringLiteral("autocorrelation.csv")), header,
                                     rows, error);
}

// time_response_band.csv: t_s, then per signal its median and 5% and 95% quantiles.
bool ExportBand(const ResultsView& results, const QDir& dir, QString* error) {
  const TrajectoryBand& band = results.band();
  const QStringList names = results.time_response()->band_signal_names();
  if (band.steps == 0 || band.signal_count != names.size()) return true;  // no band shown
  QStringList header{QStringLiteral("t_s")};
  for (const QString& name : names) {
    header << name + QStringLiteral("_median") << name + QStringLiteral("_q05")
           << name + QStringLiteral("_q95");
  }
  std::vector<QStringList> rows;
  rows.reserve(static_cast<std::size_t>(band.steps));
  for (int i = 0; i < band.steps; ++i) {
    QStringList row{bps::widgets::CsvNumber(i * band.dt)};
    for (int s = 0; s < band.signal_count; ++s) {
      const auto at = static_cast<std::size_t>(i) * band.signal_count + s;
      row << bps::widgets::CsvNumber(band.median[at]) << bps::widgets::CsvNumber(band.low[at])
          << bps::widgets::CsvNumber(band.high[at]);
    }
    rows.push_back(std::move(row));
  }
  return bps::widgets::WriteCsvTable(dir.filePath(QStringLiteral("time_response_band.csv")),
                                     header, rows, error);
}

}  // namespace

bool ExportRun(const ResultsView& results, const bps::Experiment& experiment,
               const RunBuffer& buffer, const QString& directory, QString* error) {
  if (!QDir().mkpath(directory)) {
    *error = QObject::tr("cannot create the folder %1").arg(directory);
    return false;
  }
  const QDir dir(directory);
  results.LayOutHiddenPages();
  for (const NamedPlot& plot : results.plots()) {
    for (const QString& format : bps::widgets::ExportFormats()) {
      if (!bps::widgets::ExportChart(plot.widget, dir.filePath(plot.stem + QLatin1Char('.') + format),
                                     error)) {
        return false;
      }
    }
  }
  if (results.animation()->has_drawing() && results.animation()->trajectory().steps() > 0) {
    const QString path = dir.filePath(QStringLiteral("animation.png"));
    if (!results.animation()->RenderFrame(QSize(900, 600)).save(path)) {
      *error = QObject::tr("cannot write %1").arg(path);
      return false;
    }
  }
  // One snapshot for both files (a paused run's worker may still finish its step).
  const RunRows rows = buffer.ReadAll();
  const RunInfo info = buffer.info();
  if (experiment.algorithm.Holds<bps::SmcTemperedSpec>()) {
    const int population = experiment.algorithm.As<bps::SmcTemperedSpec>().smc.particles;
    if (!ExportSmc(rows, info, population, dir, error)) return false;
  } else if (!ExportSamples(rows, info, dir.filePath(QStringLiteral("samples.csv")), error)) {
    return false;
  }
  if (!ExportCmdStan(experiment, rows, info, dir, error)) return false;
  const int first = rows.size() > 0 ? rows.iteration.front() : 0;
  if (!bps::widgets::WriteCurvesCsv(
          dir.filePath(QStringLiteral("return_curve.csv")), QStringLiteral("iteration"),
          {{QString::fromStdString(info.objective_name), rows.objective, first}}, error)) {
    return false;
  }
  if (!ExportDiagnostics(results, ToQStringList(info.parameter_names), dir, error)) return false;
  if (!ExportTestRun(experiment, buffer, dir, error)) return false;
  if (!ExportBand(results, dir, error)) return false;
  return SaveExperiment(experiment, dir.filePath(QStringLiteral("experiment.json")), error);
}

}  // namespace bps::workbench
