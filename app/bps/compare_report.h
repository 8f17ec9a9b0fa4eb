#pragma once
/// The view of a finished comparison (core/compare) on the command line: the three combined
/// CSV files of `bps compare` and its printed table. Only formatting: the statistics are
/// core/compare's (compare_table.h, compare_statistics.h).

#include <cstdio>
#include <string>

#include "compare/comparison.h"

namespace bps::cli {

/// curves.csv: preset,algorithm,quantity,iteration,rollouts,mean,sd,runs (long format).
void WriteCurves(std::FILE* file, const Comparison& comparison);
/// test_runs.csv: one row per run, its test-run figures, final curve value and point estimate.
void WriteTestRuns(std::FILE* file, const Comparison& comparison);
/// comparison.csv: one row per preset, mean and sd of each figure, the reference; for the
/// pantograph also the tracking figures in mm and table 5.5's value.
void WriteComparison(std::FILE* file, const Comparison& comparison);

/// The table on stdout: both sums beside the references, the pantograph's tracking block,
/// the learned gains and settled iterations; `seconds` is the comparison's wall time.
void PrintCompareTable(const std::string& group, const Comparison& comparison, double seconds);

}  // namespace bps::cli
