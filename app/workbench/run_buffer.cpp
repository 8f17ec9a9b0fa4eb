#include "run_buffer.h"

#include <limits>
#include <stdexcept>
#include <utility>

namespace bps::workbench {

namespace {

template <typename T>
void AppendColumn(std::vector<T>& to, const std::vector<T>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

template <typename T>
std::vector<T> Tail(const std::vector<T>& column, int first) {
  return std::vector<T>(column.begin() + first, column.end());
}

}  // namespace

void RunRows::Append(const RunRows& more) {
  if (more.first_row != first_row + size()) {
    throw std::invalid_argument("RunRows::Append: the rows do not continue these");
  }
  if (theta.empty()) theta.resize(more.theta.size());
  if (theta.size() != more.theta.size()) {
    throw std::invalid_argument("RunRows::Append: a different number of parameters");
  }
  AppendColumn(iteration, more.iteration);
  AppendColumn(chain, more.chain);
  for (std::size_t k = 0; k < theta.size(); ++k) AppendColumn(theta[k], more.theta[k]);
  AppendColumn(objective, more.objective);
  AppendColumn(accepted, more.accepted);
  AppendColumn(running_acceptance, more.running_acceptance);
  AppendColumn(scale, more.scale);
  if (values.empty()) values.resize(more.values.size());
  if (values.size() != more.values.size()) {
    throw std::invalid_argument("RunRows::Append: a different number of value columns");
  }
  for (std::size_t c = 0; c < values.size(); ++c) AppendColumn(values[c], more.values[c]);
}

void RunBuffer::Reset(std::vector<std::string> parameter_names, bps::RunObjective objective,
                      bool has_acceptance, int first_iteration, int iterations_total,
                      int expected_rows, int scale_column) {
  std::lock_guard lock(mutex_);
  info_.run += 1;
  info_.objective_name = objective.name;
  info_.objective = std::move(objective);
  info_.has_acceptance = has_acceptance;
  info_.has_scale = scale_column >= 0;
  scale_column_ = scale_column;
  info_.first_iteration = first_iteration;
  info_.iterations_total = iterations_total;
  rows_ = RunRows{};
  rows_.theta.resize(parameter_names.size());
  info_.parameter_names = std::move(parameter_names);
  const auto reserve = static_cast<std::size_t>(expected_rows > 0 ? expected_rows : 0);
  rows_.iteration.reserve(reserve);
  rows_.chain.reserve(reserve);
  for (std::vector<double>& column : rows_.theta) column.reserve(reserve);
  rows_.objective.reserve(reserve);
  rows_.accepted.reserve(reserve);
  rows_.running_acceptance.reserve(reserve);
  if (info_.has_scale) rows_.scale.reserve(reserve);
  accepted_by_chain_.clear();
  test_run_.reset();
}

void RunBuffer::Append(const IterationRecord& record) {
  std::lock_guard lock(mutex_);
  if (static_cast<std::size_t>(record.theta.size()) != rows_.theta.size()) {
    throw std::invalid_argument("RunBuffer::Append: theta has " +
                                std::to_string(record.theta.size()) + " entries, expected " +
                                std::to_string(rows_.theta.size()));
  }
  if (record.chain < 0) {
    throw std::invalid_argument("RunBuffer::Append: chain " + std::to_string(record.chain) +
                                " is negative");
  }
  rows_.iteration.push_back(record.iteration);
  rows_.chain.push_back(record.chain);
  for (std::size_t k = 0; k < rows_.theta.size(); ++k) {
    rows_.theta[k].push_back(record.theta[static_cast<Eigen::Index>(k)]);
  }
  rows_.objective.push_back(record.objective);
  // The first record fixes the value columns (a runner's are the same on every record).
  if (rows_.iteration.size() == 1) rows_.values.resize(record.values.size());
  for (std::size_t c = 0; c < rows_.values.size(); ++c) {
    rows_.values[c].push_back(c < record.values.size() ? record.values[c]
                                                       : std::numeric_limits<double>::quiet_NaN());
  }
  rows_.accepted.push_back(record.accepted ? 1 : 0);
  // Per chain: chain c's accepted proposals over its own iterations.
  const auto chain = static_cast<std::size_t>(record.chain);
  if (accepted_by_chain_.size() <= chain) accepted_by_chain_.resize(chain + 1, 0);
  if (record.accepted) ++accepted_by_chain_[chain];
  double acceptance = std::numeric_limits<double>::quiet_NaN();
  if (info_.has_acceptance) {
    acceptance = record.iteration > 0
                     ? static_cast<double>(accepted_by_chain_[chain]) / record.iteration
                     : 0.0;
  }
  rows_.running_acceptance.push_back(acceptance);
  if (scale_column_ >= 0) {
    const auto column = static_cast<std::size_t>(scale_column_);
    rows_.scale.push_back(column < record.values.size()
                              ? record.values[column]
                              : std::numeric_limits<double>::quiet_NaN());
  }
}

void RunBuffer::SetTestRun(TestRun test_run) {
  std::lock_guard lock(mutex_);
  test_run.serial = ++test_run_serial_;
  test_run_ = std::move(test_run);
}

RunRows RunBuffer::CopyRows(int first) const {
  RunRows copy;
  copy.first_row = first;
  copy.iteration = Tail(rows_.iteration, first);
  copy.chain = Tail(rows_.chain, first);
  copy.theta.reserve(rows_.theta.size());
  for (const std::vector<double>& column : rows_.theta) copy.theta.push_back(Tail(column, first));
  copy.objective = Tail(rows_.objective, first);
  copy.accepted = Tail(rows_.accepted, first);
  copy.running_acceptance = Tail(rows_.running_acceptance, first);
  if (info_.has_scale) copy.scale = Tail(rows_.scale, first);
  copy.values.reserve(rows_.values.size());
  for (const std::vector<double>& column : rows_.values) copy.values.push_back(Tail(column, first));
  return copy;
}

RunRows RunBuffer::ReadNew(RunCursor* cursor) const {
  std::lock_guard lock(mutex_);
  const bool restarted = cursor->run != info_.run;
  const int first = restarted ? 0 : cursor->rows;
  RunRows copy = CopyRows(first);
  copy.restarted = restarted;
  cursor->run = info_.run;
  cursor->rows = rows_.size();
  return copy;
}

RunRows RunBuffer::ReadAll() const {
  std::lock_guard lock(mutex_);
  RunRows copy = CopyRows(0);
  copy.restarted = true;
  return copy;
}

int RunBuffer::size() const {
  std::lock_guard lock(mutex_);
  return rows_.size();
}

RunInfo RunBuffer::info() const {
  std::lock_guard lock(mutex_);
  return info_;
}

std::optional<TestRun> RunBuffer::NewTestRun(std::uint64_t* seen_serial) const {
  std::lock_guard lock(mutex_);
  if (!test_run_ || test_run_->serial <= *seen_serial) return std::nullopt;
  *seen_serial = test_run_->serial;
  return test_run_;
}

std::optional<TestRun> RunBuffer::latest_test_run() const {
  std::lock_guard lock(mutex_);
  return test_run_;
}

}  // namespace bps::workbench
