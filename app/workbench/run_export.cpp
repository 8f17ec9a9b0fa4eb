#include "run_export.h"

#include <cstdio>

#include <QDir>
#include <QFile>
#include <QImage>

#include "animation/animation_view.h"
#include "experiment/run/cmdstan_output.h"
#include "experiment/types/algorithms/pmmh_type.h"
#include "experiment_file.h"
#include "export/csv_table.h"
#include "export/plot_export.h"
#include "pantograph_path.h"
#include "qt_strings.h"
#include "results_view.h"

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
  if (!bps::widgets::WriteSamplesCsv(path, table, error)) return false;
  return true;
}

// output_1.csv, the CmdStan file of an MCMC run (experiment/run/cmdstan_output.h), from the
// rows the buffer has: they carry no chain index (one chain, id 1), no log prior (recomputed
// from the experiment's prior, as the sampler computes it) and no run time (the timing block
// says 0 s). Nothing to write for other algorithms or before the first draw.
bool ExportCmdStan(const bps::Experiment& experiment, const RunRows& rows, const RunInfo& info,
                   const QDir& dir, QString* error) {
  if (!info.has_acceptance || !experiment.algorithm.Holds<bps::PmmhSpec>()) return true;
  bps::CmdStanChain chain = bps::PmmhCmdStanChain(1, info.parameter_names, info.has_scale);
  Eigen::VectorXd theta(static_cast<Eigen::Index>(rows.theta.size()));
  for (int i = 0; i < rows.size(); ++i) {
    if (rows.iteration[i] == 0) continue;  // the initial state, not a draw
    for (Eigen::Index k = 0; k < theta.size(); ++k) theta[k] = rows.theta[k][i];
    bps::AppendPmmhDraw(chain, theta, rows.objective[i], bps::PmmhLogPrior(experiment, theta),
                        rows.accepted[i] != 0, info.has_scale ? rows.scale[i] : 0.0);
  }
  if (chain.draws() == 0) return true;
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
  const PantographPath path = ComputePantographPath(model, test_run->trajectory);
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
  if (!ExportSamples(rows, info, dir.filePath(QStringLiteral("samples.csv")), error)) return false;
  if (!ExportCmdStan(experiment, rows, info, dir, error)) return false;
  const int first = rows.size() > 0 ? rows.iteration.front() : 0;
  if (!bps::widgets::WriteCurvesCsv(
          dir.filePath(QStringLiteral("return_curve.csv")), QStringLiteral("iteration"),
          {{QString::fromStdString(info.objective_name), rows.objective, first}}, error)) {
    return false;
  }
  if (!ExportTestRun(experiment, buffer, dir, error)) return false;
  return SaveExperiment(experiment, dir.filePath(QStringLiteral("experiment.json")), error);
}

}  // namespace bps::workbench
