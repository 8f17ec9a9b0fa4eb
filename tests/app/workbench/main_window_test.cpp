// The workbench driven as a user drives it (offscreen): pick a preset, start, see samples
// reach the plots, pause, resume, step, stop; export and check the files; an invalid option
// disables Start with the reason; a malformed experiment file is refused and the current
// experiment kept; closing mid-run is clean; the Turkish translation changes what is shown;
// the scripted mode runs the real executable.
#include <QAction>
#include <QApplication>
#include <QFile>
#include <QImage>
#include <QLineEdit>
#include <QMenuBar>
#include <QProcess>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTranslator>
#include <QXmlStreamReader>
#include <QtTest>

#include <QLineSeries>

#include "compare_window.h"
#include "experiment/run/cmdstan_output.h"
#include "forms/experiment_form.h"
#include "forms/option_editor.h"
#include "language.h"
#include "main_window.h"
#include "plots/parameter_trace_panel.h"
#include "plots/return_curve_plot.h"
#include "plots/trace_plot.h"
#include "results_view.h"

using bps::workbench::MainWindow;
using bps::workbench::RunController;

namespace {

constexpr int kRunTimeoutMs = 60000;  // generous: CI machines are shared and slow

void Type(QLineEdit* edit, const QString& text) {
  edit->selectAll();
  QTest::keyClick(edit, Qt::Key_Backspace);
  QTest::keyClicks(edit, text);
}

int TracePoints(const MainWindow& window) {
  return window.results()->traces()->plot(0)->trace_series()->count();
}

QByteArray Head(const QString& path, int bytes) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  return file.read(bytes);
}

bool IsSvg(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return false;
  QXmlStreamReader xml(&file);
  bool saw_svg = false;
  while (!xml.atEnd()) {
    xml.readNext();
    if (xml.isStartElement() && xml.name() == QLatin1String("svg")) saw_svg = true;
  }
  return saw_svg && !xml.hasError();
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);  // settings go to a test location
    QCoreApplication::setOrganizationName(QStringLiteral("bps-test"));
  }

  void StartPauseResumeStopAndSamplesReachThePlots() {
    MainWindow window;
    window.show();
    QVERIFY(window.LoadPreset(QStringLiteral("cartpole-quadratic-default")));
    window.SetIterations(200000);  // long enough to be stopped by hand
    QVERIFY(window.start_action()->isEnabled());
    window.start_action()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(window.controller().state(), RunController::State::kRunning, 5000);
    QTRY_VERIFY_WITH_TIMEOUT(TracePoints(window) > 10, kRunTimeoutMs);
    QVERIFY(!window.start_action()->isEnabled());

    window.pause_action()->trigger();
    QTRY_COMPARE(window.controller().state(), RunController::State::kPaused);
    // Paused: the worker finishes its step, then nothing more arrives.
    QTest::qWait(200);
    const int paused_rows = window.controller().buffer().size();
    QTest::qWait(300);
    QCOMPARE(window.controller().buffer().size(), paused_rows);
    // Step while paused: exactly one more iteration.
    window.step_action()->trigger();
    QTRY_COMPARE(window.controller().buffer().size(), paused_rows + 1);

    window.pause_action()->trigger();  // now "Resume"
    QTRY_COMPARE(window.controller().state(), RunController::State::kRunning);
    QTRY_VERIFY_WITH_TIMEOUT(window.controller().buffer().size() > paused_rows + 50, kRunTimeoutMs);

    window.stop_action()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(window.controller().state(), RunController::State::kStopped, 5000);
    QVERIFY(window.start_action()->isEnabled());
  }

  void AGradientRunShowsItsReturnCurveAndCanBeStartedAgain() {
    MainWindow window;
    window.show();
    QVERIFY(window.LoadPreset(QStringLiteral("cartpole-interval-gpomdp")));
    window.SetIterations(3);
    window.results()->tabs()->setCurrentWidget(window.results()->return_curve());
    for (int attempt = 0; attempt < 2; ++attempt) {
      window.StartRun();
      QTRY_COMPARE_WITH_TIMEOUT(window.controller().state(), RunController::State::kFinished,
                                kRunTimeoutMs);
      QTRY_COMPARE(window.results()->return_curve()->single_run_series()->count(), 3);
    }
    // The acceptance tab is hidden for a method without acceptance.
    for (const bps::workbench::NamedPlot& plot : window.results()->plots()) {
      QVERIFY(plot.stem != QLatin1String("acceptance"));
    }
  }

  void ExportWritesValidPlotsAndCsv() {
    MainWindow window;
    window.show();
    QVERIFY(window.LoadPreset(QStringLiteral("cartpole-quadratic-default")));
    window.SetIterations(300);
    window.StartRun();
    QTRY_COMPARE_WITH_TIMEOUT(window.controller().state(), RunController::State::kFinished,
                              kRunTimeoutMs);
    QTemporaryDir directory;
    QString error;
    QVERIFY2(window.ExportAll(directory.path(), &error), qPrintable(error));
    const QDir dir(directory.path());
    for (const char* stem : {"traces", "histograms", "return_curve", "acceptance",
                                "time_response"}) {
      const QString base = QString::fromLatin1(stem);
      QImage image(dir.filePath(base + QStringLiteral(".png")));
      QVERIFY2(!image.isNull() && image.width() > 400, stem);
      QVERIFY2(IsSvg(dir.filePath(base + QStringLiteral(".svg"))), stem);
      QCOMPARE(Head(dir.filePath(base + QStringLiteral(".pdf")), 4), QByteArray("%PDF"));
    }
    QFile samples(dir.filePath(QStringLiteral("samples.csv")));
    QVERIFY(samples.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = samples.readAll().split('\n');
    QCOMPARE(lines.first().trimmed(),
             QByteArray("iteration,k_phi,k_phi_dot,k_p,k_p_dot,log_J_hat,accepted"));
    // The header, iterations 0..300, and the empty piece after the last row's line end.
    QCOMPARE(lines.size(), 1 + 301 + 1);
    QVERIFY(lines.last().isEmpty());
    // The chain as a CmdStan file: iterations 1..300 as draws, lp__ = log J_hat + the prior's
    // log density at the draw's theta (recomputed from the experiment: the buffer has no
    // log_prior), accept_stat__ the accepted flag of samples.csv.
    QFile cmdstan(dir.filePath(QStringLiteral("output_1.csv")));
    QVERIFY(cmdstan.open(QIODevice::ReadOnly));
    QList<QByteArray> draws;
    for (const QByteArray& line : cmdstan.readAll().split('\n')) {
      if (!line.isEmpty() && !line.startsWith('#')) draws.push_back(line);
    }
    QCOMPARE(draws.first(),
             QByteArray("lp__,accept_stat__,log_J_hat__,k_phi,k_phi_dot,k_p,k_p_dot"));
    QCOMPARE(draws.size(), 1 + 300);
    for (int i = 1; i <= 300; ++i) {
      const QList<QByteArray> draw = draws[i].split(',');
      const QList<QByteArray> row = lines[i + 1].split(',');
      QCOMPARE(draw.size(), 7);
      QCOMPARE(draw[1].toDouble(), row[6].toDouble());
      const Eigen::Vector4d theta(draw[3].toDouble(), draw[4].toDouble(), draw[5].toDouble(),
                                  draw[6].toDouble());
      // Exact: both sides are the same doubles through the same arithmetic (17 digits).
      QCOMPARE(draw[0].toDouble(),
               draw[2].toDouble() + bps::PmmhLogPrior(window.experiment(), theta));
    }
    QVERIFY(Head(dir.filePath(QStringLiteral("time_response.csv")), 64).startsWith("t_s,phi_rad"));
    QVERIFY(QFile::exists(dir.filePath(QStringLiteral("experiment.json"))));
    QVERIFY(!QImage(dir.filePath(QStringLiteral("animation.png"))).isNull());
  }

  void AnInvalidOptionDisablesStartWithTheReason() {
    MainWindow window;
    window.show();
    auto* gamma = qobject_cast<bps::widgets::NumberEditor*>(window.form()->editor("gamma"));
    QVERIFY(gamma != nullptr);
    Type(gamma->line_edit(), QStringLiteral("1.5"));
    QVERIFY(!window.experiment_valid());
    QVERIFY(!window.start_action()->isEnabled());
    QVERIFY2(window.invalid_reason().startsWith(QStringLiteral("gamma")),
             qPrintable(window.invalid_reason()));
    QVERIFY(window.start_action()->toolTip().contains(QStringLiteral("gamma")));
    Type(gamma->line_edit(), QStringLiteral("0.98"));
    QVERIFY(window.experiment_valid());
    QVERIFY(window.start_action()->isEnabled());
    QCOMPARE(window.experiment().gamma, 0.98);
  }

  void AMalformedFileIsRefusedAndTheExperimentKept() {
    MainWindow window;
    QVERIFY(window.LoadPreset(QStringLiteral("cartpole-interval-n1")));
    const std::string before = bps::ExperimentToJson(window.experiment());
    QTemporaryDir directory;
    const QString path = directory.filePath(QStringLiteral("broken.json"));
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("{\"plant\": {\"type\": \"cart_pole\",, }");
    file.close();
    QVERIFY(!window.OpenExperimentFile(path, /*quiet=*/true));
    QVERIFY2(window.last_open_error().contains(QStringLiteral("malformed JSON")),
             qPrintable(window.last_open_error()));
    QCOMPARE(bps::ExperimentToJson(window.experiment()), before);
    // A valid file round-trips through Save and Open.
    const QString saved = directory.filePath(QStringLiteral("saved.json"));
    QVERIFY(window.SaveExperimentFile(saved));
    QVERIFY(window.OpenExperimentFile(saved, true));
    QCOMPARE(bps::ExperimentToJson(window.experiment()), before);
  }

  void ExportBeforeAnyRunSaysSoAndWritesNothing() {
    MainWindow window;
    QTemporaryDir directory;
    const QString target = QDir(directory.path()).filePath(QStringLiteral("out"));
    QString error;
    QVERIFY(!window.ExportAll(target, &error));
    QVERIFY2(error.contains(QStringLiteral("no run")), qPrintable(error));
    QVERIFY(!QFileInfo::exists(target));
  }

  void ClosingDuringARunEndsCleanly() {
    auto* window = new MainWindow;
    window->show();
    window->SetIterations(500000);
    window->StartRun();
    QTRY_VERIFY_WITH_TIMEOUT(window->controller().buffer().size() > 5, kRunTimeoutMs);
    QVERIFY(window->close());
    delete window;  // joins the worker; the sanitizer build checks for leaks
  }

  void CompareRunsAGroupAndFillsTheTable() {
    MainWindow window;
    bps::workbench::CompareWindow* compare = window.compare_window();
    QVERIFY(compare->SelectGroup(QStringLiteral("thesis-5.2-interval")));
    compare->SetRuns(2);
    compare->SetIterations(2);
    QSignalSpy done(compare, &bps::workbench::CompareWindow::comparisonFinished);
    compare->StartComparison();
    QVERIFY(done.wait(kRunTimeoutMs));
    QCOMPARE(done.first().at(0).toBool(), false);
    // The thesis' four methods and the tempered SMC sampler (issue 13).
    QCOMPARE(static_cast<int>(compare->results().size()), 5 * 2);
    QCOMPARE(compare->curve_plot()->curve_count(), 5);
    QCOMPARE(compare->table()->rowCount(), 5);
    QTemporaryDir directory;
    QString error;
    QVERIFY2(compare->ExportTo(directory.path(), &error), qPrintable(error));
    QVERIFY(IsSvg(QDir(directory.path()).filePath(QStringLiteral("compare_curves.svg"))));

    // The pantograph group (thesis 5.3): adaptive PD has a table row but no return curve, and
    // the figures are IAE in mm s beside table 5.5.
    QVERIFY(compare->SelectGroup(QStringLiteral("thesis-5.3")));
    compare->SetRuns(1);
    compare->SetIterations(3);
    done.clear();
    compare->StartComparison();
    QVERIFY(done.wait(kRunTimeoutMs));
    QCOMPARE(compare->table()->rowCount(), 3);
    QCOMPARE(compare->curve_plot()->curve_count(), 2);
    QVERIFY(compare->table()->horizontalHeaderItem(2)->text().contains(QStringLiteral("mm")));
    QStringList thesis;
    for (int row = 0; row < 3; ++row) {
      thesis.append(compare->table()->item(row, compare->table()->columnCount() - 1)->text());
    }
    QVERIFY2(thesis.contains(QStringLiteral("0.2457 mm")), qPrintable(thesis.join(", ")));
  }

  void TheTurkishTranslationChangesWhatIsShown() {
    QString english;
    {
      MainWindow window;
      english = window.start_action()->text();
    }
    QVERIFY(bps::workbench::InstallTranslations(*QCoreApplication::instance(), "tr"));
    {
      MainWindow window;
      QVERIFY(window.start_action()->text() != english);
      QCOMPARE(window.start_action()->text(),
               QCoreApplication::translate("bps::workbench::MainWindow", "&Start"));
      QVERIFY(window.menuBar()->actions().first()->text() != QStringLiteral("&File"));
    }
    for (QTranslator* translator : QCoreApplication::instance()->findChildren<QTranslator*>()) {
      QCoreApplication::removeTranslator(translator);
      delete translator;
    }
  }

  void EveryTurkishMessageIsTranslated() {
    // The catalogue the build compiles: no message left unfinished or empty, and every
    // placeholder of the source kept (a lost %1 would drop a number from the screen).
    QFile file(QStringLiteral(BPS_TRANSLATIONS_DIR "/bps_tr.ts"));
    QVERIFY(file.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&file);
    QString source;
    int messages = 0;
    while (!xml.atEnd()) {
      xml.readNext();
      if (!xml.isStartElement()) continue;
      if (xml.name() == QLatin1String("source")) source = xml.readElementText();
      if (xml.name() != QLatin1String("translation")) continue;
      const bool unfinished = xml.attributes().value(QLatin1String("type")) == QLatin1String("unfinished");
      const QString text = xml.readElementText(QXmlStreamReader::IncludeChildElements);
      ++messages;
      QVERIFY2(!unfinished && !text.trimmed().isEmpty(), qPrintable(source));
      for (const QString& placeholder : {QStringLiteral("%1"), QStringLiteral("%2"), QStringLiteral("%3")}) {
        QVERIFY2(source.contains(placeholder) == text.contains(placeholder), qPrintable(source));
      }
    }
    QVERIFY(!xml.hasError());
    QVERIFY(messages > 300);
  }

  void ScriptedModeRunsTheExecutableAndExports() {
    QTemporaryDir directory;
    QProcess process;
    process.start(QStringLiteral(BPS_WORKBENCH_PATH),
                  {QStringLiteral("-platform"), QStringLiteral("offscreen"),
                   QStringLiteral("--preset"), QStringLiteral("cartpole-quadratic-default"),
                   QStringLiteral("--iterations"), QStringLiteral("200"),
                   QStringLiteral("--export"), directory.path(),
                   QStringLiteral("--quit-when-done")});
    QVERIFY(process.waitForFinished(kRunTimeoutMs));
    QCOMPARE(process.exitStatus(), QProcess::NormalExit);
    QCOMPARE(process.exitCode(), 0);
    const QDir dir(directory.path());
    for (const char* name : {"traces.png", "traces.svg", "traces.pdf", "samples.csv",
                                "return_curve.csv", "time_response.csv"}) {
      QVERIFY2(QFileInfo(dir.filePath(QString::fromLatin1(name))).size() > 0, name);
    }
    // A bad option is a usage error with a message, exit code 2.
    process.start(QStringLiteral(BPS_WORKBENCH_PATH),
                  {QStringLiteral("-platform"), QStringLiteral("offscreen"),
                   QStringLiteral("--preset"), QStringLiteral("no-such-preset")});
    QVERIFY(process.waitForFinished(kRunTimeoutMs));
    QCOMPARE(process.exitCode(), 2);
    QVERIFY(process.readAllStandardError().contains("no-such-preset"));
  }
};

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
