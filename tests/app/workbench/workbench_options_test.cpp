// The workbench's command line for the thesis figures (issue 14): --figure takes a catalogue
// id, a thesis number (also one inside a range, 5.27 of 5.26-5.27), a comma list or "all";
// --runs, --fraction and --png-scale are checked against their ranges; every refusal is exit
// code 2 with a message naming the option and the value; --markdown only with --list-figures.
#include <QtTest>

#include "figures/figure_catalog.h"
#include "workbench_options.h"

using bps::workbench::ParsedOptions;
using bps::workbench::ParseWorkbenchOptions;

namespace {

ParsedOptions Parse(QStringList arguments) {
  arguments.prepend(QStringLiteral("bps-workbench"));
  return ParseWorkbenchOptions(arguments);
}

}  // namespace

class WorkbenchOptionsTest : public QObject {
  Q_OBJECT

 private slots:
  void FigureByIdNumberRangeAndAll() {
    ParsedOptions parsed = Parse({"--figure", "5.8", "--export", "out"});
    QVERIFY2(parsed.options.has_value(), qPrintable(parsed.message));
    QCOMPARE(parsed.options->figures, QStringList{"fig-5.8"});
    QCOMPARE(parsed.options->export_directory, QStringLiteral("out"));
    QCOMPARE(parsed.options->fraction, 1.0);
    QVERIFY(!parsed.options->runs.has_value());  // each figure's own
    QVERIFY(parsed.options->png_scale < 0.0);    // ExportFigure's default

    parsed = Parse({"--figure", "fig-5.26-5.27", "--export", "out"});
    QVERIFY2(parsed.options.has_value(), qPrintable(parsed.message));
    QCOMPARE(parsed.options->figures, QStringList{"fig-5.26-5.27"});
    parsed = Parse({"--figure", "5.27,5.32", "--export", "out"});
    QVERIFY2(parsed.options.has_value(), qPrintable(parsed.message));
    QCOMPARE(parsed.options->figures, (QStringList{"fig-5.26-5.27", "fig-5.32"}));

    parsed = Parse({"--figure", "all", "--runs", "2", "--fraction", "0.05", "--png-scale", "1",
                    "--export", "out"});
    QVERIFY2(parsed.options.has_value(), qPrintable(parsed.message));
    QCOMPARE(parsed.options->figures.size(), static_cast<int>(bps::FigureCatalog().size()));
    QCOMPARE(parsed.options->figures.front(),
             QString::fromStdString(bps::FigureCatalog().front().id));
    QCOMPARE(parsed.options->runs.value_or(-1), 2);
    QCOMPARE(parsed.options->fraction, 0.05);
    QCOMPARE(parsed.options->png_scale, 1.0);
    parsed = Parse({"--figure", "5.8", "--fraction", "1", "--export", "out"});
    QVERIFY2(parsed.options.has_value(), qPrintable(parsed.message));  // (0, 1] includes 1
  }

  void OneFigureWithoutExportOpensTheWindow() {
    const ParsedOptions parsed = Parse({"--figure", "5.28", "--fraction", "0.1"});
    QVERIFY2(parsed.options.has_value(), qPrintable(parsed.message));
    QCOMPARE(parsed.options->figures, QStringList{"fig-5.28"});
    QVERIFY(parsed.options->export_directory.isEmpty());
  }

  void ListFigures() {
    ParsedOptions parsed = Parse({"--list-figures"});
    QVERIFY2(parsed.options.has_value(), qPrintable(parsed.message));
    QVERIFY(parsed.options->list_figures);
    QVERIFY(!parsed.options->markdown);
    parsed = Parse({"--list-figures", "--markdown"});
    QVERIFY2(parsed.options.has_value(), qPrintable(parsed.message));
    QVERIFY(parsed.options->markdown);
  }

  void BadFigureOptionsAreUsageErrors_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("named");  // what the message must name
    QTest::newRow("unknown id") << QStringList{"--figure", "5.99", "--export", "out"} << "5.99";
    QTest::newRow("unknown in a list")
        << QStringList{"--figure", "5.8,fig-9.1", "--export", "out"} << "fig-9.1";
    QTest::newRow("unmade figure") << QStringList{"--figure", "5.19", "--export", "out"} << "5.19";
    QTest::newRow("empty id") << QStringList{"--figure", ",", "--export", "out"} << "--figure";
    QTest::newRow("a list without export") << QStringList{"--figure", "5.8,5.9"} << "--export";
    QTest::newRow("all without export") << QStringList{"--figure", "all"} << "--export";
    QTest::newRow("runs 0") << QStringList{"--figure", "5.8", "--runs", "0", "--export", "out"}
                            << "--runs";
    QTest::newRow("runs text")
        << QStringList{"--figure", "5.8", "--runs", "two", "--export", "out"} << "two";
    QTest::newRow("fraction 0")
        << QStringList{"--figure", "5.8", "--fraction", "0", "--export", "out"} << "--fraction";
    QTest::newRow("fraction negative")
        << QStringList{"--figure", "5.8", "--fraction", "-0.5", "--export", "out"} << "-0.5";
    QTest::newRow("fraction above 1")
        << QStringList{"--figure", "5.8", "--fraction", "1.5", "--export", "out"} << "1.5";
    QTest::newRow("fraction nan")
        << QStringList{"--figure", "5.8", "--fraction", "nan", "--export", "out"} << "nan";
    QTest::newRow("fraction text")
        << QStringList{"--figure", "5.8", "--fraction", "tenth", "--export", "out"} << "tenth";
    QTest::newRow("png scale 0")
        << QStringList{"--figure", "5.8", "--png-scale", "0", "--export", "out"} << "--png-scale";
    QTest::newRow("png scale huge")
        << QStringList{"--figure", "5.8", "--png-scale", "100", "--export", "out"} << "100";
    QTest::newRow("fraction without figure") << QStringList{"--fraction", "0.5"} << "--figure";
    QTest::newRow("png scale without figure") << QStringList{"--png-scale", "2"} << "--figure";
    QTest::newRow("markdown alone") << QStringList{"--markdown"} << "--list-figures";
    QTest::newRow("list and figure")
        << QStringList{"--list-figures", "--figure", "5.8", "--export", "out"} << "--figure";
  }

  void BadFigureOptionsAreUsageErrors() {
    QFETCH(QStringList, arguments);
    QFETCH(QString, named);
    const ParsedOptions parsed = Parse(arguments);
    QVERIFY(!parsed.options.has_value());
    QCOMPARE(parsed.exit_code, 2);
    QVERIFY2(parsed.message.contains(named), qPrintable(parsed.message));
  }

  void CompareRunsStillWork() {
    // --runs is shared with --compare: it still sets the comparison's runs.
    const ParsedOptions parsed = Parse({"--compare", "thesis-5.2-interval", "--runs", "3"});
    QVERIFY2(parsed.options.has_value(), qPrintable(parsed.message));
    QCOMPARE(parsed.options->compare_runs, 3);
    QVERIFY(parsed.options->figures.isEmpty());
  }
};

QTEST_GUILESS_MAIN(WorkbenchOptionsTest)
#include "workbench_options_test.moc"
