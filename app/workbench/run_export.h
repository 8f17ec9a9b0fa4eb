#pragma once
/// "Export everything" (issue 5, item 6): every plot of the run as PNG, SVG and PDF
/// (<stem>.png, ...), the samples (samples.csv; for an MCMC run also output_1.csv, the chain as
/// a CmdStan CSV for ArviZ, CmdStanPy, CmdStanR), the learning curve (return_curve.csv), the latest
/// test run's time response (time_response.csv; for the pantograph also path.csv with the
/// end-effector and reference positions), a frame of the plant animation (animation.png) and the
/// experiment itself (experiment.json) into one folder. CSV files are RFC 4180 with a header row
/// and units in the column names.

#include <QString>

#include "experiment/experiment.h"
#include "run_buffer.h"

namespace bps::workbench {

class ResultsView;

/// False with `*error` naming the file that could not be written; files written before stay.
bool ExportRun(const ResultsView& results, const bps::Experiment& experiment,
               const RunBuffer& buffer, const QString& directory, QString* error);

}  // namespace bps::workbench
