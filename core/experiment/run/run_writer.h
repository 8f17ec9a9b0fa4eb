#pragma once
/// The one writer of a run's results, whichever its algorithm: the runner names its table, its
/// columns and its summary fields (experiment_runner.h), and this turns them into the files
/// `bps run` leaves (and the workbench exports):
///   samples.csv | learning.csv  iteration, the theta columns, the value columns, chain
///   summary.json                complete, experiment, source, seed, parameter_names, seconds,
///                               and the algorithm's own fields
///   experiment.json             the experiment actually run, ExperimentToJson

#include <cstdio>
#include <string>

#include "experiment/run/experiment_runner.h"

namespace bps {

/// Writes the table of `runner`'s records to `file` (RFC 4180 CSV, doubles so that they read
/// back exactly, whole numbers as integers).
void WriteRunTable(std::FILE* file, const ExperimentRunner& runner);

/// The summary.json document (pretty-printed, ends with a newline) of a finished run of
/// `experiment`; `source` is the file or "preset NAME" it came from.
std::string RunSummaryJson(const ExperimentRunner& runner, const Experiment& experiment,
                           const std::string& source, double seconds);

}  // namespace bps
