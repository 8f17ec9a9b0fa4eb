// Behaviour pinned across refactors: for every shipped preset, a short `bps run` with a fixed
// seed writes the same per-iteration values (samples.csv or learning.csv), the same summary
// figures and the same experiment.json as the outputs committed under tests/data/pinned/.
//
// What counts as "the same": every column of the pinned table is present with the same values
// (a refactor may add columns, e.g. a chain index, but not change or drop one); every key of the
// pinned summary.json is present with the same value, except the wall-clock ones; and the
// experiment written back equals the pinned one. Numbers agree to a relative 1e-12: exact up
// to a reordering of floating-point sums, far below anything a real change of behaviour gives
// (a different accept/reject or gradient step moves values in their leading digits).
//
// A new preset has no pinned outputs and fails here until they are made, deliberately: run this
// test with BPS_UPDATE_PINNED=1 to (re)write tests/data/pinned/, and commit the result only when
// the change is meant to change behaviour.
#include <cmath>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include "experiment/presets/presets.h"
#include "support/cli_files.h"
#include "support/cli_runner.h"

namespace {

using bps::testing::ReadJson;
using bps::testing::ReadLines;

// 25 iterations: enough for a PMMH chain to accept and reject, for a gradient method to take
// steps of both signs, for adaptive PD to move its gains; a few seconds for all presets.
constexpr char kIterations[] = "25";
constexpr char kSeed[] = "11";
constexpr double kRelativeTolerance = 1e-12;

// Keys of summary.json that depend on the machine's speed, not on the run's numbers.
const QStringList kWallClockKeys = {"seconds", "brief_report", "rollouts_per_second"};
const QStringList kTables = {"samples.csv", "learning.csv"};

bool UpdateRequested() { return qEnvironmentVariableIntValue("BPS_UPDATE_PINNED") == 1; }

bool SameNumber(double pinned, double actual) {
  if (std::isnan(pinned) || std::isnan(actual)) return std::isnan(pinned) && std::isnan(actual);
  if (pinned == actual) return true;  // also equal infinities
  return std::abs(pinned - actual) <= kRelativeTolerance * std::max(std::abs(pinned), 1.0);
}

// "" when `actual` holds every value of `pinned`, else the first difference, at `path`.
QString JsonDifference(const QJsonValue& pinned, const QJsonValue& actual, const QString& path,
                       const QStringList& ignored_keys = {}) {
  if (pinned.isDouble() && actual.isDouble()) {
    return SameNumber(pinned.toDouble(), actual.toDouble())
               ? QString()
               : QStringLiteral("%1: pinned %2, now %3")
                     .arg(path)
                     .arg(pinned.toDouble(), 0, 'g', 17)
                     .arg(actual.toDouble(), 0, 'g', 17);
  }
  if (pinned.type() != actual.type()) return path + QStringLiteral(": the value's type changed");
  if (pinned.isArray()) {
    const QJsonArray a = pinned.toArray();
    const QJsonArray b = actual.toArray();
    if (a.size() != b.size()) {
      return QStringLiteral("%1: %2 elements pinned, %3 now").arg(path).arg(a.size()).arg(b.size());
    }
    for (qsizetype i = 0; i < a.size(); ++i) {
      const QString problem = JsonDifference(a[i], b[i], QStringLiteral("%1[%2]").arg(path).arg(i));
      if (!problem.isEmpty()) return problem;
    }
    return QString();
  }
  if (pinned.isObject()) {
    const QJsonObject a = pinned.toObject();
    const QJsonObject b = actual.toObject();
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (ignored_keys.contains(it.key())) continue;
      const QString key_path = path.isEmpty() ? it.key() : path + "." + it.key();
      if (!b.contains(it.key())) return key_path + QStringLiteral(": missing");
      const QString problem = JsonDifference(it.value(), b.value(it.key()), key_path);
      if (!problem.isEmpty()) return problem;
    }
    return QString();
  }
  return pinned == actual ? QString()
                          : QStringLiteral("%1: pinned %2, now %3")
                                .arg(path, pinned.toVariant().toString(),
                                     actual.toVariant().toString());
}

// "" when the table at `actual_path` has every column of the pinned one with the same values.
QString TableDifference(const QString& pinned_path, const QString& actual_path) {
  const QStringList pinned = ReadLines(pinned_path);
  const QStringList actual = ReadLines(actual_path);
  if (pinned.isEmpty()) return pinned_path + ": empty or unreadable";
  if (actual.isEmpty()) return actual_path + ": not written";
  if (pinned.size() != actual.size()) {
    return QStringLiteral("%1 rows pinned, %2 now").arg(pinned.size()).arg(actual.size());
  }
  const QStringList pinned_header = pinned.front().split(',');
  const QStringList actual_header = actual.front().split(',');
  for (qsizetype column = 0; column < pinned_header.size(); ++column) {
    const qsizetype now = actual_header.indexOf(pinned_header[column]);
    if (now < 0) return QStringLiteral("column %1 is gone").arg(pinned_header[column]);
    for (qsizetype row = 1; row < pinned.size(); ++row) {
      const QString a = pinned[row].split(',').value(column);
      const QString b = actual[row].split(',').value(now);
      bool a_number = false;
      bool b_number = false;
      const double x = a.toDouble(&a_number);
      const double y = b.toDouble(&b_number);
      const bool same = a_number && b_number ? SameNumber(x, y) : a == b;
      if (!same) {
        return QStringLiteral("row %1, column %2: pinned %3, now %4")
            .arg(row)
            .arg(pinned_header[column], a, b);
      }
    }
  }
  return QString();
}

bool CopyReplacing(const QString& from, const QString& to) {
  QFile::remove(to);
  return QFile::copy(from, to);
}

}  // namespace

class PinnedOutputsTest : public QObject {
  Q_OBJECT

 private slots:
  void EveryPresetWritesThePinnedOutputs_data() {
    QTest::addColumn<QString>("preset");
    for (const bps::PresetInfo& preset : bps::ListPresets()) {
      QTest::newRow(preset.name.c_str()) << QString::fromStdString(preset.name);
    }
  }

  void EveryPresetWritesThePinnedOutputs() {
    QFETCH(QString, preset);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QStringList arguments = {"run", "--preset", preset, "--iterations", kIterations,
                             "--seed", kSeed, "--out", "run"};
    if (preset.endsWith(QStringLiteral("-smc"))) {
      // A tempered SMC preset's iteration is a whole stage of M K N rollouts: 3 stages of 20
      // theta-particles pin its behaviour (reweighting, resampling, moves) in well under a
      // second, where its own population (800 with N = 1, 200 with N = 100) would take a
      // minute.
      arguments = QStringList{"run", "--preset", preset, "--iterations", "3", "--population",
                              "20", "--seed", kSeed, "--out", "run"};
    }
    const auto result = bps::testing::RunCli(BPS_CLI_PATH, dir.path(), arguments, 600000);
    QVERIFY2(result.exit_code == 0, qPrintable(result.err));
    const QDir run(dir.filePath("run"));
    const QDir pinned(QStringLiteral(BPS_TEST_DATA_DIR "/pinned/") + preset);

    if (UpdateRequested()) {
      QVERIFY(QDir().mkpath(pinned.path()));
      for (const QString& table : kTables) {
        QFile::remove(pinned.filePath(table));
        if (run.exists(table)) QVERIFY(CopyReplacing(run.filePath(table), pinned.filePath(table)));
      }
      QVERIFY(CopyReplacing(run.filePath("summary.json"), pinned.filePath("summary.json")));
      QVERIFY(CopyReplacing(run.filePath("experiment.json"), pinned.filePath("experiment.json")));
      return;
    }

    QVERIFY2(pinned.exists("summary.json"),
             qPrintable("no pinned outputs for " + preset +
                        " (make them with BPS_UPDATE_PINNED=1, see this file's header)"));
    int tables = 0;
    for (const QString& table : kTables) {
      if (!pinned.exists(table)) continue;
      ++tables;
      const QString problem = TableDifference(pinned.filePath(table), run.filePath(table));
      QVERIFY2(problem.isEmpty(), qPrintable(table + ": " + problem));
    }
    QCOMPARE(tables, 1);
    const QString summary = JsonDifference(ReadJson(pinned.filePath("summary.json")),
                                           ReadJson(run.filePath("summary.json")), QString(),
                                           kWallClockKeys);
    QVERIFY2(summary.isEmpty(), qPrintable("summary.json: " + summary));
    const QString experiment = JsonDifference(ReadJson(pinned.filePath("experiment.json")),
                                              ReadJson(run.filePath("experiment.json")), QString());
    QVERIFY2(experiment.isEmpty(), qPrintable("experiment.json: " + experiment));
  }
};

QTEST_MAIN(PinnedOutputsTest)
#include "pinned_outputs_test.moc"
