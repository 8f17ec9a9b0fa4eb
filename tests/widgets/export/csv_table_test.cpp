// RFC 4180 CSV: quoting, CRLF rows, a header row, full double precision, and the run helpers'
// columns, each read back with ParseCsv (and the raw bytes checked where the format says so).

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <vector>

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include "export/csv_table.h"
#include "plants/cart_pole.h"
#include "plants/pantograph/pantograph.h"

using namespace bps::widgets;

namespace {

QByteArray ReadAll(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  return file.readAll();
}

std::vector<QStringList> ReadCsv(const QString& path) {
  bool ok = false;
  std::vector<QStringList> rows = ParseCsv(ReadAll(path), &ok);
  if (!ok) rows.clear();
  return rows;
}

}  // namespace

class CsvTableTest : public QObject {
  Q_OBJECT

 private slots:
  void FieldsAreQuotedOnlyWhenNeeded() {
    QCOMPARE(CsvField("plain"), QStringLiteral("plain"));
    QCOMPARE(CsvField("a,b"), QStringLiteral("\"a,b\""));
    QCOMPARE(CsvField("say \"hi\""), QStringLiteral("\"say \"\"hi\"\"\""));
    QCOMPARE(CsvField("two\nlines"), QStringLiteral("\"two\nlines\""));
    QCOMPARE(CsvField("cr\r"), QStringLiteral("\"cr\r\""));
    QCOMPARE(CsvField(""), QString());
  }

  void QuotingRoundTripsWithAHeaderAndCrlf() {
    const QStringList header = {"name", "note, with comma", "quote \"q\""};
    const std::vector<QStringList> rows = {{"PMMH", "line one\nline two", "\"starts with a quote"},
                                           {"", "trailing,", "\u03b8 = 1.5 (Unicode)"},
                                           {"x\r\ny", "\"\"", ","}};
    const QString path = dir_.filePath("quoting.csv");
    QString error;
    QVERIFY2(WriteCsvTable(path, header, rows, &error), qPrintable(error));
    const QByteArray bytes = ReadAll(path);
    QVERIFY(bytes.startsWith("name,\"note, with comma\",\"quote \"\"q\"\"\"\r\n"));
    QVERIFY(bytes.endsWith("\r\n"));
    const std::vector<QStringList> back = ReadCsv(path);
    QCOMPARE(back.size(), rows.size() + 1);
    QCOMPARE(back[0], header);
    for (std::size_t r = 0; r < rows.size(); ++r) QCOMPARE(back[r + 1], rows[r]);
  }

  void ParserRejectsBrokenQuotes() {
    bool ok = true;
    ParseCsv("\"open,1\r\n", &ok);
    QVERIFY(!ok);
    ParseCsv("\"closed\"junk,1\r\n", &ok);
    QVERIFY(!ok);
    const auto rows = ParseCsv("a,b\nc,d", &ok);  // bare LF, no final line end
    QVERIFY(ok);
    QCOMPARE(rows.size(), std::size_t{2});
    QCOMPARE(rows[1], QStringList({"c", "d"}));
  }

  void NumbersKeepFullPrecision() {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
    std::uniform_int_distribution<int> exponent(-300, 300);
    for (int i = 0; i < 2000; ++i) {
      const double value = std::ldexp(mantissa(rng), exponent(rng));
      const QString text = CsvNumber(value);
      QCOMPARE(std::strtod(text.toLatin1().constData(), nullptr), value);  // bit for bit
    }
    QCOMPARE(CsvNumber(0.1), QStringLiteral("0.1"));  // shortest form, not 0.10000000000000001
    QCOMPARE(CsvNumber(-2.0), QStringLiteral("-2"));
    QCOMPARE(CsvNumber(std::numeric_limits<double>::quiet_NaN()), QStringLiteral("nan"));
    QCOMPARE(CsvNumber(-std::numeric_limits<double>::infinity()), QStringLiteral("-inf"));
  }

  void SamplesHaveIterationThetaObjectiveAccepted() {
    std::vector<bps::ChainSample> samples(3);
    for (int i = 0; i < 3; ++i) {
      samples[i].iteration = i;
      samples[i].theta = Eigen::Vector2d(1.0 + i, -0.1 * i);
      samples[i].log_j_hat = -100.0 / (i + 1);
      samples[i].accepted = (i == 2);
    }
    const QString path = dir_.filePath("samples.csv");
    QString error;
    QVERIFY2(WriteSamplesCsv(path, {"k_phi", "k_p"}, samples, &error), qPrintable(error));
    const auto rows = ReadCsv(path);
    QCOMPARE(rows.size(), std::size_t{4});
    QCOMPARE(rows[0], QStringList({"iteration", "k_phi", "k_p", "log_J_hat", "accepted"}));
    QCOMPARE(rows[3], QStringList({"2", "3", "-0.2", CsvNumber(-100.0 / 3), "1"}));
    QCOMPARE(rows[2][4], QStringLiteral("0"));
    // A sample of the wrong dimension is an error, not a ragged table.
    QVERIFY(!WriteSamplesCsv(dir_.filePath("bad.csv"), {"k_phi"}, samples, &error));
    QVERIFY(!QFile::exists(dir_.filePath("bad.csv")));
  }

  void GradientSamplesHaveNoAcceptedColumn() {
    SampleTable table;
    table.parameter_names = {"k"};
    table.objective_name = "average_return";
    table.iterations = {1, 2};
    table.theta = {0.5, 0.75};
    table.objective = {-3.0, -2.5};
    const QString path = dir_.filePath("gradient.csv");
    QString error;
    QVERIFY2(WriteSamplesCsv(path, table, &error), qPrintable(error));
    const auto rows = ReadCsv(path);
    QCOMPARE(rows[0], QStringList({"iteration", "k", "average_return"}));
    QCOMPARE(rows[2], QStringList({"2", "0.75", "-2.5"}));
  }

  void AdaptiveSamplesEndWithTheScale() {
    // As `bps run` writes an adaptive run: ..., accepted, scale (the proposal's global scale).
    SampleTable table;
    table.parameter_names = {"k"};
    table.iterations = {0, 1};
    table.theta = {0.0, 0.25};
    table.objective = {-4.0, -3.5};
    table.accepted = {false, true};
    table.scale = {0.1888, 0.2};
    const QString path = dir_.filePath("adaptive.csv");
    QString error;
    QVERIFY2(WriteSamplesCsv(path, table, &error), qPrintable(error));
    const auto rows = ReadCsv(path);
    QCOMPARE(rows[0], QStringList({"iteration", "k", "log_J_hat", "accepted", "scale"}));
    QCOMPARE(rows[2], QStringList({"1", "0.25", "-3.5", "1", "0.2"}));
    table.scale.pop_back();  // a column of another length is refused, nothing written
    QVERIFY(!WriteSamplesCsv(dir_.filePath("bad_scale.csv"), table, &error));
  }

  void CurvesLeaveMissingIterationsEmpty() {
    std::vector<NamedCurve> curves(2);
    curves[0] = {"PMMH_mean", {1.0, 2.0, 3.0}, 0};
    curves[1] = {"PMMH_sd", {0.5}, 2};
    const QString path = dir_.filePath("curves.csv");
    QString error;
    QVERIFY2(WriteCurvesCsv(path, "iteration", curves, &error), qPrintable(error));
    const auto rows = ReadCsv(path);
    QCOMPARE(rows.size(), std::size_t{4});
    QCOMPARE(rows[0], QStringList({"iteration", "PMMH_mean", "PMMH_sd"}));
    QCOMPARE(rows[1], QStringList({"0", "1", ""}));
    QCOMPARE(rows[3], QStringList({"2", "3", "0.5"}));
  }

  void TrajectoryColumnsCarryUnits() {
    bps::Trajectory trajectory;
    trajectory.state_dim = 4;
    trajectory.action_dim = 1;
    trajectory.dt = 0.02;
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 4; ++k) trajectory.states.push_back(10.0 * i + k);
      trajectory.actions.push_back(-5.0 * i);
      trajectory.rewards.push_back(i == 2 ? -1e8 : -0.5);
    }
    const QString path = dir_.filePath("trajectory.csv");
    QString error;
    QVERIFY2(WriteTrajectoryCsv(path, trajectory, {"phi", "phi_dot", "p", "p_dot"}, {"a"}, &error),
             qPrintable(error));
    const auto rows = ReadCsv(path);
    QCOMPARE(rows.size(), std::size_t{4});
    QCOMPARE(rows[0], QStringList({"t_s", "phi_rad", "phi_dot_rad_per_s", "p_m", "p_dot_m_per_s",
                                   "a_N", "reward"}));
    // The shortest round-trip form of -1e8 is "-1e+08" (std::to_chars), which every reader parses.
    QCOMPARE(rows[3], QStringList({"0.04", "20", "21", "22", "23", "-10", "-1e+08"}));
    // Names that do not match the dimensions are refused.
    QVERIFY(!WriteTrajectoryCsv(path, trajectory, {"phi"}, {"a"}, &error));
    QVERIFY(!error.isEmpty());
    // The plant's names and units give the same file for the cart-pole.
    const QString from_plant = dir_.filePath("trajectory_plant.csv");
    QVERIFY2(WriteTrajectoryCsv(from_plant, trajectory, bps::CartPole(), &error),
             qPrintable(error));
    QCOMPARE(ReadAll(from_plant), ReadAll(path));  // the refused write left `path` alone
    // The pantograph's actions carry the unit its control law gives them.
    bps::Trajectory pantograph;
    pantograph.state_dim = bps::PantographPlant::kStateDim;
    pantograph.action_dim = bps::PantographPlant::kActionDim;
    pantograph.dt = 0.001;
    pantograph.states.assign(bps::PantographPlant::kStateDim, 0.0);
    pantograph.actions.assign(bps::PantographPlant::kActionDim, 0.0);
    pantograph.rewards.push_back(0.0);
    const QString pantograph_path = dir_.filePath("pantograph.csv");
    QVERIFY2(WriteTrajectoryCsv(pantograph_path, pantograph, bps::PantographPlant(), &error),
             qPrintable(error));
    QCOMPARE(ReadCsv(pantograph_path).at(0),
             QStringList({"t_s", "e_x_m", "e_y_m", "e_x_dot_m_per_s", "e_y_dot_m_per_s", "q1_rad",
                          "q2_rad", "q1_dot_rad_per_s", "q2_dot_rad_per_s", "t_s",
                          "a_x_m_per_s2", "a_y_m_per_s2", "reward"}));
  }

  void UnwritableDirectoryIsReported() {
    QString error;
    QVERIFY(!WriteCsvTable(dir_.filePath("missing/dir/x.csv"), {"a"}, {}, &error));
    QVERIFY(error.contains(QStringLiteral("missing")));
  }

  void FailedWriteKeepsTheOldFile() {
    // An atomic write: the first version stays until a complete new one replaces it.
    const QString path = dir_.filePath("keep.csv");
    QString error;
    QVERIFY(WriteCsvTable(path, {"v"}, {{"1"}}, &error));
    SampleTable ragged;
    ragged.parameter_names = {"k"};
    ragged.iterations = {1};
    QVERIFY(!WriteSamplesCsv(path, ragged, &error));  // theta and objective are missing
    QCOMPARE(ReadAll(path), QByteArray("v\r\n1\r\n"));
  }

 private:
  QTemporaryDir dir_;
};

QTEST_GUILESS_MAIN(CsvTableTest)
#include "csv_table_test.moc"
