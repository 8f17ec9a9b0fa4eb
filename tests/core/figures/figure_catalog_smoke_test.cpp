// Every figure of the catalogue (core/figures/figure_catalog.h) runs and builds (figure_run.h)
// with a tiny iteration fraction and two runs: each has panels, each panel series, and each
// series as many x as y (and, for a band, as many low and high). A smoke test of the whole
// catalogue in seconds; the numbers themselves are checked in figure_build_test.cpp.
#include <chrono>
#include <cstdio>
#include <string>

#include <QtTest>

#include "figures/figure_catalog.h"
#include "figures/figure_data.h"
#include "figures/figure_run.h"

namespace bps {

namespace {

// Small enough that the catalogue's 40-odd figures run in seconds (the 5.2 PMMH presets'
// 50,000 iterations become 25, a gradient preset's 500 batches 1), large enough that every
// PMMH chain has a last quarter of several samples.
constexpr double kTinyFraction = 0.0005;

}  // namespace

class FigureCatalogSmokeTest : public QObject {
  Q_OBJECT

 private slots:
  void EveryFigureBuilds() {
    FigureOptions options;
    options.runs = 2;  // two, so that the bands have an sd
    options.iteration_fraction = kTinyFraction;
    double total_seconds = 0.0;
    for (const FigureSpec& spec : FigureCatalog()) {
      const auto start = std::chrono::steady_clock::now();
      FigureRun run(spec, options);
      double last_progress = 0.0;
      while (!run.done()) {
        run.Step();
        QVERIFY(run.progress() >= last_progress);
        last_progress = run.progress();
      }
      QCOMPARE(run.progress(), 1.0);
      QCOMPARE(run.records().size(), 2 * run.plan().entries.size());
      const FigureData figure = run.Build();
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      total_seconds += seconds;
      std::printf("  %-14s %3zu panels in %d columns  %6.2f s\n", spec.id.c_str(),
                  figure.panels.size(), figure.columns, seconds);
      for (const std::string& note : figure.notes) std::printf("      note: %s\n", note.c_str());
      QCOMPARE(figure.id, spec.id);
      QCOMPARE(figure.numbers, spec.numbers);
      QCOMPARE(figure.title, spec.title);
      QVERIFY2(!figure.panels.empty(), spec.id.c_str());
      QVERIFY(figure.columns >= 1 && figure.columns <= 4);
      // The scaled run says so beneath the figure.
      bool scaled_note = false;
      for (const std::string& note : figure.notes) {
        scaled_note = scaled_note || note == "iterations scaled by 0.0005";
      }
      QVERIFY2(scaled_note, spec.id.c_str());
      for (const FigurePanel& panel : figure.panels) {
        QVERIFY2(!panel.series.empty(), (spec.id + ": a panel without series").c_str());
        for (const FigureSeries& series : panel.series) {
          const std::string what = spec.id + ", series " + series.name;
          QVERIFY2(!series.x.empty(), what.c_str());
          QVERIFY2(series.x.size() == series.y.size(), what.c_str());
          if (series.style == SeriesStyle::kBand) {
            QVERIFY2(series.low.size() == series.x.size(), what.c_str());
            QVERIFY2(series.high.size() == series.x.size(), what.c_str());
          } else {
            QVERIFY2(series.low.empty() && series.high.empty(), what.c_str());
          }
        }
      }
    }
    std::printf("  the whole catalogue: %.1f s\n", total_seconds);
  }
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::FigureCatalogSmokeTest)
#include "figure_catalog_smoke_test.moc"
