// End-to-end tests of the command line on the pantograph (issue 4): `bps simulate` prints the
// tracking figures and writes the path columns, `bps run` runs adaptive PD and writes its
// files, and `bps compare` reports table 5.5's figures for the thesis-5.3 group.

#include <cmath>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include "support/cli_files.h"
#include "support/cli_runner.h"

namespace {

using bps::testing::ReadLines;

bps::testing::CliResult Bps(const QString& directory, const QStringList& arguments) {
  return bps::testing::RunCli(BPS_CLI_PATH, directory, arguments, 600000);
}

// The number after `label` in `text` (e.g. "RMSE x 0.27"), NaN when absent.
double NumberAfter(const QString& text, const QString& label) {
  const QRegularExpression pattern(QRegularExpression::escape(label) +
                                   R"(\s+([-+0-9.eE]+))");
  const QRegularExpressionMatch match = pattern.match(text);
  return match.hasMatch() ? match.captured(1).toDouble() : NAN;
}

}  // namespace

class BpsPantographCliTest : public QObject {
  Q_OBJECT

 private slots:
  void SimulatePrintsTrackingAndWritesThePath() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const auto result = Bps(dir.path(), {"simulate", "--preset", "pantograph-5p3-pmmh", "--theta",
                                         "100,100,20,20", "--noise-free", "--out", "path.csv"});
    QCOMPARE(result.exit_code, 0);
    QVERIFY2(result.out.contains("tracking (mm): RMSE x"), qPrintable(result.out));
    const double rmse_x = NumberAfter(result.out, "RMSE x");
    const double iae_x = NumberAfter(result.out, "(mm s): x");
    // A stable PD on the mismatched model tracks the 20 mm circle to within a fraction of a mm
    // but not perfectly: between 1 um and 5 mm.
    QVERIFY2(rmse_x > 1e-3 && rmse_x < 5.0, qPrintable(result.out));
    QVERIFY2(iae_x > 0.0, qPrintable(result.out));
    const QStringList lines = ReadLines(dir.filePath("path.csv"));
    QCOMPARE(lines.size(), 5001);  // header and 5000 steps
    const QStringList header = lines.front().split(',');
    for (const char* column : {"q1", "q2", "q1_dot", "q2_dot", "tau1", "tau2", "x", "y", "x_ref",
                               "y_ref"}) {
      QVERIFY2(header.contains(column), column);
    }
    QCOMPARE(header.count("t"), 1);  // the plant's time state, not a second time column
    // Row 1 is home: x = 0 and y = cw = 225.14 mm, on the reference.
    const QStringList first = lines[1].split(',');
    const int y = header.indexOf("y");
    const int y_ref = header.indexOf("y_ref");
    QVERIFY(std::abs(first[y].toDouble() - 0.22514) < 1e-12);
    QVERIFY(std::abs(first[y_ref].toDouble() - 0.22514) < 1e-12);
    // The error column is the reference minus the end effector, at every step (rounding of
    // %.17g values: 1e-12 m).
    const int e_y = header.indexOf("e_y");
    for (int row = 1; row < lines.size(); row += 499) {
      const QStringList fields = lines[row].split(',');
      const double difference = fields[y_ref].toDouble() - fields[y].toDouble();
      QVERIFY(std::abs(difference - fields[e_y].toDouble()) < 1e-12);
    }
    // The RMSE printed is the CSV's: sqrt(mean e_x^2) in mm (printed to 6 digits).
    const int e_x = header.indexOf("e_x");
    double squares = 0.0;
    for (int row = 1; row < lines.size(); ++row) {
      const double value = lines[row].split(',')[e_x].toDouble();
      squares += value * value;
    }
    QVERIFY(std::abs(1000.0 * std::sqrt(squares / 5000) - rmse_x) < 1e-5 * rmse_x);
  }

  void RunAdaptivePdWritesItsFiles() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const auto result = Bps(dir.path(), {"run", "--preset", "pantograph-5p3-adaptive-pd",
                                         "--iterations", "5", "--quiet", "--out", "apd"});
    QCOMPARE(result.exit_code, 0);
    QVERIFY2(result.out.contains("adaptive_pd: 5 runs (stopped: max iterations)"),
             qPrintable(result.out));
    const QStringList lines = ReadLines(dir.filePath("apd/learning.csv"));
    QCOMPARE(lines.size(), 6);
    QCOMPARE(lines.front(), QString("iteration,kp_x,kp_y,kd_x,kd_y,cost_mm2s,mean_abs_error_mm,"
                                    "discounted_return,failed_at,chain"));
    // The MIT rule only raises kp (e^2 >= 0): run 5's kp_x exceeds run 1's, which exceeds the
    // preset's 100.
    const double kp_first = lines[1].split(',')[1].toDouble();
    const double kp_last = lines[5].split(',')[1].toDouble();
    QVERIFY(kp_first > 100.0 && kp_last > kp_first);
    QFile summary_file(dir.filePath("apd/summary.json"));
    QVERIFY(summary_file.open(QIODevice::ReadOnly));
    const QJsonObject summary = QJsonDocument::fromJson(summary_file.readAll()).object();
    QCOMPARE(summary["stop_reason"].toString(), QString("max iterations"));
    QCOMPARE(summary["iterations"].toInt(), 5);
    QCOMPARE(summary["final_theta"].toArray()[0].toDouble(), kp_last);
    QVERIFY(QFile::exists(dir.filePath("apd/experiment.json")));
    // PMMH-only options are refused for it.
    const auto refused = Bps(dir.path(), {"run", "--preset", "pantograph-5p3-adaptive-pd",
                                          "--particles", "3", "--out", "other"});
    QCOMPARE(refused.exit_code, 2);
    QVERIFY2(refused.err.contains("--particles: only for pmmh"), qPrintable(refused.err));
    QVERIFY(!QDir(dir.filePath("other")).exists());
  }

  void CompareReportsTableFiveFive() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const auto result = Bps(dir.path(), {"compare", "thesis-5.3", "--runs", "1", "--iterations",
                                         "3", "--quiet", "--out", "cmp"});
    QCOMPARE(result.exit_code, 0);
    QVERIFY2(result.out.contains("thesis' table 5.5"), qPrintable(result.out));
    for (const char* thesis : {"0.2457", "0.7454", "0.2842"}) {
      QVERIFY2(result.out.contains(thesis), thesis);
    }
    QVERIFY2(result.out.contains("adaptive_pd"), qPrintable(result.out));
    const QStringList rows = ReadLines(dir.filePath("cmp/comparison.csv"));
    QCOMPARE(rows.size(), 4);  // header and pmmh, enac, adaptive_pd
    QVERIFY(rows.front().contains("rmse_x_mm_mean"));
    QVERIFY(rows.front().endsWith("thesis_table_5_5_iae_mm"));
    QVERIFY(rows[1].startsWith("pantograph-5p3-pmmh,pmmh,"));
    QVERIFY(rows[3].startsWith("pantograph-5p3-adaptive-pd,adaptive_pd,"));
    QVERIFY(rows[3].endsWith(",0.2842"));
  }
};

QTEST_GUILESS_MAIN(BpsPantographCliTest)
#include "bps_pantograph_cli_test.moc"
