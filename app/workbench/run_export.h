#pragma once
/// "Export everything" (issue 5, item 6): every plot of the run as PNG, SVG and PDF
/// (<stem>.png, ...), the samples (samples.csv; for an MCMC run also output_1.csv, the chain as
/// a CmdStan CSV for ArviZ, CmdStanPy, CmdStanR), the learning curve (return_curve.csv), the latest
/// test run's time response (time_response.csv; for the pantograph also path.csv with the
/// end-effector and reference positions), a frame of the plant animation (animation.png) and the
/// experiment itself (experiment.json) into one folder. Issue 12: the convergence diagnostics
/// as shown (diagnostics.csv: one row per parameter) and the chains' autocorrelations
/// (autocorrelation.csv: one row per lag), their pages among the plots ("diagnostics",
/// "autocorrelation"), and the posterior band of the time response when one is shown
/// (time_response_band.csv: t_s, then <signal>_median, _q05, _q95); the caller refreshes the view first (ResultsView::RefreshAllPages). CSV files are RFC 4180 with a header row
/// and units in the column names. samples.csv of several chains ends with a "chain" column.
/// Issue 13: a tempered SMC run's samples.csv is the newest complete stage's population
/// (iteration, theta, log_J_hat, stage, particle, weight: at the end the weighted posterior
/// sample), populations.csv every stage's records in those columns, stages.csv one row per
/// stage (stage, beta, ess, acceptance, log_evidence, records) and the Stages page is among
/// the plots ("stages").

#include <QString>

#include "experiment/experiment.h"
#include "run_buffer.h"

namespace bps::workbench {

class ResultsView;

/// False with `*error` naming the file that could not be written; files written before stay.
bool ExportRun(const ResultsView& results, const bps::Experiment& experiment,
               const RunBuffer& buffer, const QString& directory, QString* error);

}  // namespace bps::workbench
