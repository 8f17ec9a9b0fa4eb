#pragma once
/// The one writer of a run's results, whichever its algorithm: the runner names its table, its
/// columns and its summary fields (experiment_runner.h), and this turns them into the files
/// `bps run` leaves (and the workbench exports):
///   samples.csv | learning.csv  iteration, the theta columns, the value columns, chain
///                               (from table_first_record(); extra_tables() are the
///                               runner's own text, written beside it by the caller)
///   summary.json                complete, experiment, source, seed, parameter_names, seconds,
///                               and the algorithm's own fields
///   experiment.json             the experiment actually run, ExperimentToJson

#include <cstddef>
#include <cstdio>
#include <functional>
#include <string>

#include "experiment/run/experiment_runner.h"

namespace bps {

/// Writes the table of `runner`'s records to `file` (RFC 4180 CSV, doubles so that they read
/// back exactly, whole numbers as integers): the records from runner.table_first_record() on
/// (every record but a tempered SMC run's, whose table is its final population).
void WriteRunTable(std::FILE* file, const ExperimentRunner& runner);

/// The same table of records()[first ..] (every record for first = 0: a tempered SMC run's
/// populations.csv), as text.
std::string RunTableText(const ExperimentRunner& runner, std::size_t first);

/// What `write` writes to the FILE* it is given, as text (a memory stream): how a runner
/// makes its extra tables with a CsvWriter.
std::string TextWrittenBy(const std::function<void(std::FILE*)>& write);

/// The summary.json document (pretty-printed, ends with a newline) of a finished run of
/// `experiment`; `source` is the file or "preset NAME" it came from.
std::string RunSummaryJson(const ExperimentRunner& runner, const Experiment& experiment,
                           const std::string& source, double seconds);

}  // namespace bps
