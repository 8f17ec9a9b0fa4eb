// RunBuffer: the columns hold exactly the records appended, a cursor reads each row once and
// notices a new run, running acceptance is the cumulative fraction, and test runs are served
// once per reader.
#include <cmath>
#include <cstdint>
#include <optional>

#include <QtTest>

#include "run_buffer.h"

namespace bps::workbench {
namespace {

// An objective with only its name, as the buffer stores it.
bps::RunObjective Objective(const char* name) {
  bps::RunObjective objective;
  objective.name = name;
  return objective;
}

IterationRecord Record(int iteration, double a, double b, double objective, bool accepted) {
  IterationRecord record;
  record.iteration = iteration;
  record.theta = Eigen::Vector2d(a, b);
  record.objective = objective;
  record.accepted = accepted;
  return record;
}

}  // namespace

class RunBufferTest : public QObject {
  Q_OBJECT

 private slots:
  void ColumnsHoldTheRecords() {
    RunBuffer buffer;
    buffer.Reset({"k1", "k2"}, Objective("log_J_hat"), true, 0, 4, 5);
    const RunInfo info = buffer.info();
    QCOMPARE(info.run, std::uint64_t{1});
    QCOMPARE(info.parameter_names, (std::vector<std::string>{"k1", "k2"}));
    QCOMPARE(info.objective_name, std::string("log_J_hat"));
    QCOMPARE(info.iterations_total, 4);
    // Iteration 0 (no proposal), then accepted, rejected, accepted, accepted.
    buffer.Append(Record(0, 1.0, 2.0, -5.0, false));
    buffer.Append(Record(1, 1.5, 2.5, -4.0, true));
    buffer.Append(Record(2, 1.5, 2.5, -4.0, false));
    buffer.Append(Record(3, 0.5, 3.0, -3.0, true));
    buffer.Append(Record(4, 0.25, 3.5, -2.0, true));
    const RunRows rows = buffer.ReadAll();
    QCOMPARE(rows.size(), 5);
    QCOMPARE(rows.first_row, 0);
    QCOMPARE(rows.iteration, (std::vector<int>{0, 1, 2, 3, 4}));
    QCOMPARE(rows.theta.size(), std::size_t{2});
    QCOMPARE(rows.theta[0], (std::vector<double>{1.0, 1.5, 1.5, 0.5, 0.25}));
    QCOMPARE(rows.theta[1], (std::vector<double>{2.0, 2.5, 2.5, 3.0, 3.5}));
    QCOMPARE(rows.objective, (std::vector<double>{-5.0, -4.0, -4.0, -3.0, -2.0}));
    QCOMPARE(rows.accepted, (std::vector<std::uint8_t>{0, 1, 0, 1, 1}));
    // Accepted so far / iterations so far: 1/1, 1/2, 2/3, 3/4 (exact in binary but 2/3,
    // computed the same way here).
    QCOMPARE(rows.running_acceptance, (std::vector<double>{0.0, 1.0, 0.5, 2.0 / 3.0, 0.75}));
    QCOMPARE(buffer.size(), 5);
  }

  void NoAcceptanceIsNaN() {
    RunBuffer buffer;
    buffer.Reset({"k1", "k2"}, Objective("average_return"), false, 1, 2, 2);
    buffer.Append(Record(1, 1.0, 2.0, -10.0, false));
    buffer.Append(Record(2, 1.1, 2.1, -9.0, false));
    const RunRows rows = buffer.ReadAll();
    QCOMPARE(rows.size(), 2);
    QVERIFY(std::isnan(rows.running_acceptance[0]) && std::isnan(rows.running_acceptance[1]));
    QVERIFY(!buffer.info().has_acceptance);
  }

  void CursorReadsEachRowOnce() {
    RunBuffer buffer;
    buffer.Reset({"k1", "k2"}, Objective("log_J_hat"), true, 0, 10, 11);
    RunCursor cursor;
    RunRows mine = buffer.ReadNew(&cursor);  // a fresh cursor: the run is new to it
    QVERIFY(mine.restarted);
    QCOMPARE(mine.size(), 0);
    for (int i = 0; i <= 3; ++i) buffer.Append(Record(i, i, -i, i * 0.5, i % 2 == 1));
    RunRows more = buffer.ReadNew(&cursor);
    QVERIFY(!more.restarted);
    QCOMPARE(more.first_row, 0);
    QCOMPARE(more.size(), 4);
    mine.Append(more);
    QCOMPARE(buffer.ReadNew(&cursor).size(), 0);  // nothing new
    for (int i = 4; i <= 6; ++i) buffer.Append(Record(i, i, -i, i * 0.5, i % 2 == 1));
    more = buffer.ReadNew(&cursor);
    QCOMPARE(more.first_row, 4);
    QCOMPARE(more.iteration, (std::vector<int>{4, 5, 6}));
    mine.Append(more);
    const RunRows all = buffer.ReadAll();
    QCOMPARE(mine.iteration, all.iteration);
    QCOMPARE(mine.theta, all.theta);
    QCOMPARE(mine.objective, all.objective);
    QCOMPARE(mine.accepted, all.accepted);
    QCOMPARE(mine.running_acceptance, all.running_acceptance);
    // Rows that do not continue are refused rather than silently misplaced.
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, mine.Append(more));
  }

  void ResetStartsANewRunForReaders() {
    RunBuffer buffer;
    buffer.Reset({"k1", "k2"}, Objective("log_J_hat"), true, 0, 3, 4);
    RunCursor cursor;
    buffer.Append(Record(0, 1, 1, 0, false));
    buffer.Append(Record(1, 2, 2, 0, true));
    buffer.ReadNew(&cursor);
    buffer.Reset({"k1", "k2"}, Objective("log_J_hat"), true, 0, 3, 4);
    buffer.Append(Record(0, 7, 7, 0, false));
    const RunRows rows = buffer.ReadNew(&cursor);
    QVERIFY(rows.restarted);
    QCOMPARE(rows.first_row, 0);
    QCOMPARE(rows.theta[0], std::vector<double>{7.0});
    QCOMPARE(cursor.run, std::uint64_t{2});
    QCOMPARE(cursor.rows, 1);
  }

  void ScaleColumnIsKeptWhenTheRunHasOne() {
    // An adaptive run: values (log_J_hat, log_prior, accepted, scale), scale at index 3.
    RunBuffer buffer;
    buffer.Reset({"k1", "k2"}, Objective("log_J_hat"), true, 0, 3, 4, 3);
    QVERIFY(buffer.info().has_scale);
    for (int i = 0; i < 3; ++i) {
      IterationRecord record = Record(i, 1.0, 2.0, -1.0, i > 0);
      record.values = {-1.0, 0.0, i > 0 ? 1.0 : 0.0, 0.5 / (i + 1)};
      buffer.Append(record);
    }
    IterationRecord short_record = Record(3, 1.0, 2.0, -1.0, false);
    short_record.values = {-1.0};  // no scale in it: NaN, not a crash
    buffer.Append(short_record);
    RunCursor cursor;
    RunRows rows = buffer.ReadNew(&cursor);
    QCOMPARE(rows.scale.size(), std::size_t{4});
    QCOMPARE(rows.scale[0], 0.5);
    QCOMPARE(rows.scale[2], 0.5 / 3);
    QVERIFY(std::isnan(rows.scale[3]));
    // The GUI's copy grows by appends, scale included.
    IterationRecord more = Record(4, 1.0, 2.0, -1.0, true);
    more.values = {-1.0, 0.0, 1.0, 0.125};
    buffer.Append(more);
    rows.Append(buffer.ReadNew(&cursor));
    QCOMPARE(rows.scale.size(), std::size_t{5});
    QCOMPARE(rows.scale[4], 0.125);
    // A plain run has no scale column at all.
    buffer.Reset({"k1", "k2"}, Objective("log_J_hat"), true, 0, 3, 4);
    QVERIFY(!buffer.info().has_scale);
    buffer.Append(Record(0, 1.0, 2.0, -1.0, false));
    QVERIFY(buffer.ReadAll().scale.empty());
  }

  void WrongThetaSizeIsRefused() {
    RunBuffer buffer;
    buffer.Reset({"k1", "k2", "k3"}, Objective("log_J_hat"), true, 0, 3, 4);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, buffer.Append(Record(0, 1, 2, 0, false)));
    QCOMPARE(buffer.size(), 0);
  }

  void TestRunIsServedOncePerReader() {
    RunBuffer buffer;
    buffer.Reset({"k1", "k2"}, Objective("log_J_hat"), true, 0, 3, 4);
    std::uint64_t seen = 0;
    QVERIFY(!buffer.NewTestRun(&seen));
    TestRun run;
    run.theta = Eigen::Vector2d(1.0, 2.0);
    run.iteration = 3;
    run.trajectory.rewards = {-1.0, -2.0};
    buffer.SetTestRun(run);
    const std::optional<TestRun> got = buffer.NewTestRun(&seen);
    QVERIFY(got.has_value());
    QCOMPARE(got->iteration, 3);
    QCOMPARE(got->trajectory.steps(), 2);
    QVERIFY(got->theta == run.theta);
    QCOMPARE(seen, got->serial);
    QVERIFY(!buffer.NewTestRun(&seen));  // already seen
    run.iteration = 9;
    buffer.SetTestRun(run);
    QCOMPARE(buffer.NewTestRun(&seen)->iteration, 9);
    // A new run clears it, but serials keep increasing, so old cursors stay valid.
    buffer.Reset({"k1", "k2"}, Objective("log_J_hat"), true, 0, 3, 4);
    QVERIFY(!buffer.latest_test_run());
    buffer.SetTestRun(run);
    QVERIFY(buffer.NewTestRun(&seen).has_value());
  }
};

}  // namespace bps::workbench

QTEST_APPLESS_MAIN(bps::workbench::RunBufferTest)
#include "run_buffer_test.moc"
