// FigureView and ExportFigure: a hand-made figure with every series style, a log axis and an
// equal-aspect panel is drawn in display units on a grid of panels, and exported as a PNG of
// the promised size, an SVG, a PDF and a CSV holding exactly the figure's doubles.

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <vector>

#include <QAreaSeries>
#include <QChart>
#include <QChartView>
#include <QDir>
#include <QFile>
#include <QGridLayout>
#include <QImage>
#include <QLabel>
#include <QLegend>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QScatterSeries>
#include <QTemporaryDir>
#include <QValueAxis>
#include <QXmlStreamReader>
#include <QtTest>

#include "export/plot_export.h"
#include "figures/figure_data.h"
#include "figures/figure_panel_plot.h"
#include "figures/figure_view.h"

using bps::FigureAxis;
using bps::FigureData;
using bps::FigurePanel;
using bps::FigureSeries;
using bps::SeriesStyle;
using bps::widgets::ExportFigure;
using bps::widgets::FigurePanelPlot;
using bps::widgets::FigureView;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kLongLine = 20000;  // points of panel 2's line: far more than pixel columns

FigureAxis Axis(const char* quantity, const char* unit, const char* display_unit = nullptr,
                double scale = 1.0) {
  FigureAxis axis;
  axis.quantity = quantity;
  axis.unit = unit;
  axis.display_unit = display_unit ? display_unit : unit;
  axis.display_scale = scale;
  return axis;
}

FigureSeries Series(const char* name, SeriesStyle style) {
  FigureSeries series;
  series.name = name;
  series.style = style;
  return series;
}

// Six panels in three columns, one of each kind the thesis' figures need.
FigureData SampleFigure() {
  FigureData figure;
  figure.id = "fig-test";
  figure.numbers = "5.8";
  figure.title = "Convergence, equal load";
  figure.columns = 3;
  figure.notes = {"2 runs, not 5."};

  // 1: convergence bands (mean +- sd) against rollouts.
  FigurePanel convergence;
  convergence.title = "Convergence";
  convergence.x = Axis("rollouts", "");
  convergence.y = Axis("return R", "");
  for (const char* name : {"eNAC", "PMMH"}) {
    FigureSeries band = Series(name, SeriesStyle::kBand);
    const double offset = name[0] == 'e' ? 0.0 : 5.0;
    for (int i = 0; i < 200; ++i) {
      band.x.push_back(100.0 * i);
      band.y.push_back(-100.0 + offset + 80.0 * (1.0 - std::exp(-0.02 * i)));
      band.low.push_back(band.y.back() - 4.0);
      band.high.push_back(band.y.back() + 3.0);
    }
    convergence.series.push_back(band);
  }
  figure.panels.push_back(convergence);

  // 2: a tracking error in metres shown in millimetres, long enough to be decimated, with a
  // NaN (a diverged sample) that is not drawn; a comma in the title (quoted in the CSV).
  FigurePanel tracking;
  tracking.title = "Tracking, x";
  tracking.x = Axis("t", "s");
  tracking.y = Axis("e_x", "m", "mm", 1000.0);
  for (const char* name : {"eNAC", "GPOMDP"}) {
    FigureSeries line = Series(name, SeriesStyle::kLine);
    const double amplitude = name[0] == 'e' ? 2e-4 : 5e-4;
    for (int i = 0; i < kLongLine; ++i) {
      line.x.push_back(1e-3 * i);
      line.y.push_back(amplitude * std::sin(0.7 + 2.0 * kPi * 1e-3 * i) * std::exp(-1e-4 * i));
    }
    line.y[100] = kNaN;
    tracking.series.push_back(line);
  }
  figure.panels.push_back(tracking);

  // 3: -R on a log axis (thesis Fig. 5.34): the zero and negative values cannot be drawn.
  FigurePanel log_return;
  log_return.x = Axis("rollouts", "");
  log_return.y = Axis("-R", "");
  log_return.y.log_scale = true;
  FigureSeries cost = Series("eNAC", SeriesStyle::kLine);
  const std::vector<double> costs = {500.0, 120.0, 0.0, 30.0, -4.0, 2.5, 0.8};
  for (std::size_t i = 0; i < costs.size(); ++i) {
    cost.x.push_back(1000.0 * static_cast<double>(i));
    cost.y.push_back(costs[i]);
  }
  log_return.series.push_back(cost);
  figure.panels.push_back(log_return);

  // 4: a path against its circle (Fig. 5.28), in mm, one millimetre as long on both axes.
  FigurePanel path;
  path.title = "Paths";
  path.x = Axis("x", "m", "mm", 1000.0);
  path.y = Axis("y", "m", "mm", 1000.0);
  path.equal_aspect = true;
  FigureSeries circle = Series("reference", SeriesStyle::kDashed);
  FigureSeries actual = Series("eNAC", SeriesStyle::kLine);
  for (int i = 0; i <= 400; ++i) {
    const double angle = 2.0 * kPi * i / 400.0;
    circle.x.push_back(0.020 * std::cos(angle));
    circle.y.push_back(0.22514 + 0.020 * std::sin(angle));
    actual.x.push_back(0.0205 * std::cos(angle + 0.05));
    actual.y.push_back(0.22514 + 0.0195 * std::sin(angle + 0.05));
  }
  path.series = {circle, actual};
  figure.panels.push_back(path);

  // 5: posterior samples of two gains (Fig. 5.32): thousands of points.
  FigurePanel scatter;
  scatter.title = "Posterior samples";
  scatter.x = Axis("k_phi", "N/rad");
  scatter.y = Axis("k_p", "N/m");
  FigureSeries samples = Series("PMMH", SeriesStyle::kScatter);
  std::mt19937_64 rng(7);  // fixed seed: the same cloud every run
  std::normal_distribution<double> normal;
  for (int i = 0; i < 3000; ++i) {
    samples.x.push_back(40.0 + 3.0 * normal(rng));
    samples.y.push_back(8.0 + 0.5 * normal(rng) + 0.1 * samples.x.back());
  }
  scatter.series.push_back(samples);
  figure.panels.push_back(scatter);

  // 6: two overlaid histograms.
  FigurePanel histogram;
  histogram.title = "Histogram of k_phi";
  histogram.x = Axis("k_phi", "N/rad");
  histogram.y = Axis("count", "");
  for (const char* name : {"PMMH", "AMCMC"}) {
    FigureSeries bars = Series(name, SeriesStyle::kBars);
    bars.bar_width = 0.5;
    const double centre = name[0] == 'P' ? 40.0 : 41.0;
    for (int b = 0; b < 20; ++b) {
      const double x = 35.0 + 0.5 * b + 0.25;
      bars.x.push_back(x);
      bars.y.push_back(std::round(300.0 * std::exp(-0.5 * (x - centre) * (x - centre) / 2.0)));
    }
    histogram.series.push_back(bars);
  }
  figure.panels.push_back(histogram);
  return figure;
}

FigurePanelPlot* Panel(const FigureView& view, int index) {
  return qobject_cast<FigurePanelPlot*>(view.panel(index));
}

// The caption above panel `index` (its title, and its legend unless the figure shares one).
QLabel* Caption(const FigureView& view, int index) {
  const QList<QLabel*> captions = view.findChildren<QLabel*>(QStringLiteral("panel_caption"));
  return index < captions.size() ? captions[index] : nullptr;
}

QLabel* Legend(const FigureView& view) {
  return view.findChild<QLabel*>(QStringLiteral("figure_legend"));
}

// One CSV record (RFC 4180 quoting, as CsvWriter writes it).
QStringList SplitCsvLine(const QString& line) {
  QStringList fields;
  QString field;
  bool quoted = false;
  for (int i = 0; i < line.size(); ++i) {
    const QChar c = line[i];
    if (quoted) {
      if (c == u'"' && i + 1 < line.size() && line[i + 1] == u'"') {
        field += u'"';
        ++i;
      } else if (c == u'"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == u'"') {
      quoted = true;
    } else if (c == u',') {
      fields.append(field);
      field.clear();
    } else {
      field += c;
    }
  }
  fields.append(field);
  return fields;
}

// Bit-equal, NaN equal to NaN: the CSV must give back the very doubles.
bool SameDouble(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

QByteArray ReadAll(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  return file.readAll();
}

}  // namespace

class FigureViewTest : public QObject {
  Q_OBJECT

 private slots:
  void PanelsAreLaidOutInColumns() {
    FigureView view;
    view.SetFigure(SampleFigure());
    QCOMPARE(view.panel_count(), 6);
    auto* grid = view.findChild<QGridLayout*>();
    QVERIFY(grid);
    for (int i = 0; i < 6; ++i) {
      QVERIFY(Panel(view, i));
      int row = -1, column = -1, row_span = 0, column_span = 0;
      grid->getItemPosition(grid->indexOf(view.panel(i)), &row, &column, &row_span, &column_span);
      QCOMPARE(row, 2 * (i / 3) + 1);  // beneath its caption
      QCOMPARE(column, i % 3);
    }
    // The title says which thesis figure this stands for; the note is shown beneath.
    bool title = false, note = false;
    for (QLabel* label : view.findChildren<QLabel*>()) {
      title = title || label->text() == QStringLiteral("Fig. 5.8: Convergence, equal load");
      note = note || (label->text().contains(QStringLiteral("2 runs, not 5")) &&
                      !label->isHidden());
    }
    QVERIFY(title);
    QVERIFY(note);
    // A second figure replaces the first; without notes there is no note label.
    FigureData two = SampleFigure();
    two.panels.resize(2);
    two.notes.clear();
    two.numbers = "5.26-5.27";
    view.SetFigure(two);
    QCOMPARE(view.panel_count(), 2);
    QCOMPARE(view.findChildren<FigurePanelPlot*>().size(), 2);
    for (QLabel* label : view.findChildren<QLabel*>()) {
      QVERIFY(!label->text().contains(QStringLiteral("2 runs")) || label->isHidden());
    }
    QCOMPARE(view.windowTitle(), QStringLiteral("Figs. 5.26-5.27: Convergence, equal load"));
  }

  void AxesCarryDisplayUnitsAndValuesAreScaled() {
    const FigureData figure = SampleFigure();
    FigureView view;
    view.SetFigure(figure);
    FigurePanelPlot* tracking = Panel(view, 1);
    QCOMPARE(tracking->shown_x_axis()->titleText(), QStringLiteral("t [s]"));
    QCOMPARE(tracking->shown_y_axis()->titleText(), QStringLiteral("e_x [mm]"));
    QCOMPARE(Panel(view, 0)->shown_y_axis()->titleText(), QStringLiteral("return R"));
    QXYSeries* line = tracking->series_named(QStringLiteral("eNAC"));
    QVERIFY(line);
    const FigureSeries& si = figure.panels[1].series[0];
    // The very product the panel computes: exactly equal.
    QCOMPARE(line->points().front().y(), si.y[0] * 1000.0);
    QCOMPARE(line->points().front().x(), si.x[0]);
    QCOMPARE(line->points().back().x(), si.x.back());
    // Decimated for the screen (at most two points per column and the ends), NaN left out.
    QVERIFY(line->count() < kLongLine / 2);
    for (const QPointF& p : line->points()) QVERIFY(std::isfinite(p.y()));
    // The axis holds the scaled data: 0.5 mm amplitude shows as about +-0.5.
    auto* y_axis = qobject_cast<QValueAxis*>(tracking->shown_y_axis());
    QVERIFY(y_axis);
    QVERIFY(y_axis->min() < -0.4 && y_axis->min() > -1.0);
    QVERIFY(y_axis->max() > 0.4 && y_axis->max() < 1.0);
  }

  void AViewRangeKeepsADivergingSeriesOffTheAxis() {
    // The core's view (FigureAxis::view_low/high, display-scaled) sets the y range; the series
    // that leaves it is still drawn whole (clipped by the plot area).
    FigureData figure;
    figure.id = "fig-view";
    FigurePanel panel;
    panel.y.quantity = "e_x";
    panel.y.unit = "m";
    panel.y.display_unit = "mm";
    panel.y.display_scale = 1000.0;
    panel.y.view_low = -0.001;
    panel.y.view_high = 0.001;
    FigureSeries calm;
    calm.name = "MCMC";
    calm.x = {0.0, 1.0};
    calm.y = {-0.001, 0.001};
    FigureSeries wild = calm;
    wild.name = "eNAC";
    wild.y = {0.0, -5.0};
    panel.series = {calm, wild};
    figure.panels.push_back(panel);
    FigureView view;
    view.SetFigure(figure);
    auto* y_axis = qobject_cast<QValueAxis*>(Panel(view, 0)->shown_y_axis());
    QVERIFY(y_axis);
    // +-1 mm padded by 5 % and widened to round ticks: well inside +-2 mm, far from -5000 mm.
    QVERIFY(y_axis->min() <= -1.0 && y_axis->min() > -2.0);
    QVERIFY(y_axis->max() >= 1.0 && y_axis->max() < 2.0);
    QCOMPARE(Panel(view, 0)->series_named(QStringLiteral("eNAC"))->points().back().y(), -5000.0);
  }

  void LogAxisDrawsOnlyPositiveValues() {
    FigureView view;
    view.SetFigure(SampleFigure());
    FigurePanelPlot* panel = Panel(view, 2);
    auto* log_axis = qobject_cast<QLogValueAxis*>(panel->shown_y_axis());
    QVERIFY(log_axis);
    QCOMPARE(log_axis->base(), 10.0);
    // The log axis replaced the value axis: it is the chart's only vertical axis.
    const QList<QAbstractAxis*> vertical = panel->chart()->axes(Qt::Vertical);
    QCOMPARE(vertical.size(), 1);
    QCOMPARE(vertical.front(), panel->shown_y_axis());
    QXYSeries* line = panel->series_named(QStringLiteral("eNAC"));
    QVERIFY(line);
    QCOMPARE(line->count(), 5);  // 500, 120, 30, 2.5, 0.8: not 0, not -4
    for (const QPointF& p : line->points()) QVERIFY(p.y() > 0.0);
    QCOMPARE(line->attachedAxes().size(), 2);
    QVERIFY(line->attachedAxes().contains(log_axis));
    // Whole decades around [0.8, 500] (and a millionth more, so the end labels show).
    QVERIFY(std::abs(log_axis->min() / 0.1 - 1.0) < 1e-5);
    QVERIFY(std::abs(log_axis->max() / 1000.0 - 1.0) < 1e-5);
  }

  void BandsScatterAndBarsAreDrawn() {
    const FigureData figure = SampleFigure();
    FigureView view;
    view.SetFigure(figure);
    FigurePanelPlot* convergence = Panel(view, 0);
    for (const char* name : {"eNAC", "PMMH"}) {
      QAreaSeries* band = convergence->area_named(QString::fromLatin1(name));
      QVERIFY(band);
      QVERIFY(band->upperSeries() && band->lowerSeries());
      QVERIFY(band->color().alpha() < 255);  // translucent over the other curve
      QVERIFY(qobject_cast<QLineSeries*>(convergence->series_named(QString::fromLatin1(name))));
    }
    const FigureSeries& enac = figure.panels[0].series[0];
    QAreaSeries* band = convergence->area_named(QStringLiteral("eNAC"));
    QCOMPARE(band->upperSeries()->points().front().y(), enac.high[0]);
    QCOMPARE(band->lowerSeries()->points().front().y(), enac.low[0]);
    // The band and its mean line share the colour.
    QColor fill = band->color();
    fill.setAlpha(255);
    QCOMPARE(fill, convergence->series_named(QStringLiteral("eNAC"))->pen().color());

    auto* scatter = qobject_cast<QScatterSeries*>(Panel(view, 4)->series_named("PMMH"));
    QVERIFY(scatter);
    QCOMPARE(scatter->count(), 3000);  // samples are never thinned
    QVERIFY(scatter->color().alpha() < 128);  // thousands of points: light
    QVERIFY(scatter->markerSize() <= 6.0);

    FigurePanelPlot* histogram = Panel(view, 5);
    for (const FigureSeries& bars : figure.panels[5].series) {
      QAreaSeries* area = histogram->area_named(QString::fromStdString(bars.name));
      QVERIFY(area);
      QVERIFY(area->color().alpha() < 255);  // overlaid histograms show through
      // Four corners per bar, each bar bar_width wide around its centre, at its height.
      const QList<QPointF> outline = area->upperSeries()->points();
      QCOMPARE(outline.size(), 4 * static_cast<int>(bars.x.size()));
      QCOMPARE(outline[1], QPointF(bars.x[0] - 0.25, bars.y[0]));
      QCOMPARE(outline[2], QPointF(bars.x[0] + 0.25, bars.y[0]));
    }
    auto* count_axis = qobject_cast<QValueAxis*>(histogram->shown_y_axis());
    QCOMPARE(count_axis->min(), 0.0);  // bars stand on the axis

    // The dashed reference is a dashed line; the path is solid.
    FigurePanelPlot* path = Panel(view, 3);
    QCOMPARE(path->series_named("reference")->pen().style(), Qt::DashLine);
    QCOMPARE(path->series_named("eNAC")->pen().style(), Qt::SolidLine);
    QCOMPARE(path->series_named("eNAC")->count(), 401);  // a path goes back in x: all kept
  }

  void NamesKeepTheirColourAndLegendsAreNotRepeated() {
    FigureView view;
    view.SetFigure(SampleFigure());
    const QColor enac = Panel(view, 0)->series_named("eNAC")->pen().color();
    QCOMPARE(Panel(view, 1)->series_named("eNAC")->pen().color(), enac);
    QCOMPARE(Panel(view, 2)->series_named("eNAC")->pen().color(), enac);
    QCOMPARE(Panel(view, 3)->series_named("eNAC")->pen().color(), enac);
    QVERIFY(Panel(view, 1)->series_named("GPOMDP")->pen().color() != enac);
    // The charts' own legends (one row, names cut to "cart...") are never shown.
    for (int i = 0; i < 6; ++i) QVERIFY(!Panel(view, i)->chart()->legend()->isVisible());
    // Different names in each panel: each caption has its title and its own legend, the
    // names in their colours; no shared legend.
    QVERIFY(Legend(view)->isHidden());
    QCOMPARE(Caption(view, 1)->text().count(QStringLiteral("eNAC")), 1);
    QVERIFY(Caption(view, 1)->text().contains(QStringLiteral("GPOMDP")));
    QVERIFY(Caption(view, 1)->text().contains(QStringLiteral("<b>Tracking, x</b>")));
    QVERIFY(Caption(view, 1)->text().contains(enac.name()));
    QVERIFY(Caption(view, 3)->text().contains(QStringLiteral("reference")));
    QVERIFY(Caption(view, 5)->text().contains(QStringLiteral("AMCMC")));

    // Every panel the same names (one per signal, say): one legend, beneath the title; the
    // captions keep their titles only.
    FigureData same = SampleFigure();
    same.columns = 2;
    same.panels = {same.panels[1], same.panels[1], same.panels[1], same.panels[1]};
    same.panels[3].title.clear();
    view.SetFigure(same);
    QVERIFY(!Legend(view)->isHidden());
    QVERIFY(Legend(view)->text().contains(QStringLiteral("GPOMDP")));
    for (int i = 0; i < 3; ++i) {
      QVERIFY(!Caption(view, i)->text().contains(QStringLiteral("GPOMDP")));
      QVERIFY(Caption(view, i)->text().contains(QStringLiteral("Tracking")));
    }
    QVERIFY(Caption(view, 3)->isHidden());  // nothing to say

    // One series named as its panel (a column of traces): no legend at all.
    FigureData traces = SampleFigure();
    traces.panels = {traces.panels[2], traces.panels[2]};
    traces.panels[0].title = "eNAC";
    traces.panels[1].series[0].name = "GPOMDP";
    traces.panels[1].title = "GPOMDP";
    view.SetFigure(traces);
    QVERIFY(Legend(view)->isHidden());
    QCOMPARE(Caption(view, 0)->text(), QStringLiteral("<b>eNAC</b>"));
  }

  void PlotAreasOfARowLineUp() {
    // A long legend wraps onto more lines above one panel than above its neighbour; the
    // neighbour's caption grows as tall, so the plot areas still start at the same height.
    FigureData figure = SampleFigure();
    figure.columns = 2;
    figure.panels = {figure.panels[1], figure.panels[2], figure.panels[1], figure.panels[2]};
    for (const char* name : {"cartpole-fuzzy-absolute-reinforce", "cartpole-fuzzy-interval-gpomdp",
                             "cartpole-fuzzy-absolute-enac"}) {
      FigureSeries extra = figure.panels[0].series[0];
      extra.name = name;
      figure.panels[0].series.push_back(extra);
    }
    FigureView view;
    view.SetFigure(figure);
    view.resize(960, 760);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QTRY_VERIFY(Panel(view, 0)->chart()->plotArea().height() > 100.0);
    QTest::qWait(50);  // let the labels' relayout settle
    // The legend of panel 1 wraps, and is not cut: every name is in it whole.
    QLabel* short_caption = Caption(view, 1);
    QVERIFY(Caption(view, 0)->height() >= 2 * short_caption->heightForWidth(short_caption->width()));
    QCOMPARE(short_caption->height(), Caption(view, 0)->height());
    QVERIFY(Caption(view, 0)->text().contains(QStringLiteral("cartpole-fuzzy-absolute-reinforce")));
    const auto top = [&view](int i) {
      FigurePanelPlot* panel = Panel(view, i);
      return panel->chart_view()->mapTo(&view, QPoint(0, 0)).y() +
             panel->chart()->plotArea().top();
    };
    QCOMPARE(top(0), top(1));
    QCOMPARE(top(2), top(3));
    QVERIFY(top(2) > top(0));
  }

  void EqualAspectKeepsAUnitAsLongOnBothAxes() {
    FigureView view;
    view.SetFigure(SampleFigure());
    view.resize(1440, 680);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    FigurePanelPlot* path = Panel(view, 3);
    QTRY_VERIFY(path->chart()->plotArea().width() > 200.0);
    QTest::qWait(50);  // let the labels' relayout settle
    const QRectF area = path->chart()->plotArea();
    auto* x = qobject_cast<QValueAxis*>(path->shown_x_axis());
    auto* y = qobject_cast<QValueAxis*>(path->shown_y_axis());
    const double x_per_pixel = (x->max() - x->min()) / area.width();
    const double y_per_pixel = (y->max() - y->min()) / area.height();
    // Equal up to the plot area's rounding to whole pixels (under 1 % at these sizes).
    QVERIFY2(std::abs(x_per_pixel / y_per_pixel - 1.0) < 1e-2,
             qPrintable(QStringLiteral("%1 vs %2 mm/px").arg(x_per_pixel).arg(y_per_pixel)));
    // The whole circle (radius 20.5 mm about (0, 225.14 mm)) is inside.
    QVERIFY(x->min() <= -20.5 && x->max() >= 20.5);
    QVERIFY(y->min() <= 225.14 - 20.0 && y->max() >= 225.14 + 20.0);
    // The same round tick step on both axes.
    QCOMPARE(x->tickType(), QValueAxis::TicksDynamic);
    QCOMPARE(x->tickInterval(), y->tickInterval());
  }

  void NarrowPanelsShowFewerXLabelsNotCutOnes() {
    // Rollouts 0 to 6000: seven labels of four digits fit a wide panel, not a narrow one.
    FigureData figure = SampleFigure();
    figure.panels = {figure.panels[2]};
    figure.panels[0].y.log_scale = false;
    FigureView view;
    view.SetFigure(figure);
    auto* x = qobject_cast<QValueAxis*>(Panel(view, 0)->shown_x_axis());
    QCOMPARE(x->min(), 0.0);
    QCOMPARE(x->max(), 6000.0);
    QCOMPARE(x->tickCount(), 7);
    view.resize(1200, 500);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QTRY_VERIFY(Panel(view, 0)->chart()->plotArea().width() > 900.0);
    QCOMPARE(x->tickType(), QValueAxis::TicksFixed);
    view.resize(250, 300);
    QTRY_VERIFY(Panel(view, 0)->chart()->plotArea().width() < 250.0);
    QTRY_COMPARE(x->tickType(), QValueAxis::TicksDynamic);
    // Every 2nd or 5th tick of 1000: still round, on the same grid, from the axis' start.
    QVERIFY(x->tickInterval() == 2000.0 || x->tickInterval() == 5000.0);
    QCOMPARE(x->tickAnchor(), 0.0);
    // And back.
    view.resize(1200, 500);
    QTRY_COMPARE(x->tickType(), QValueAxis::TicksFixed);
  }

  void BadSeriesDoNotCrash() {
    FigureData figure;
    figure.id = "bad";
    figure.columns = 0;  // read as 1
    FigurePanel panel;
    FigureSeries short_y = Series("a", SeriesStyle::kLine);
    short_y.x = {1.0, 2.0, 3.0, 4.0};
    short_y.y = {1.0, 2.0};
    FigureSeries band = Series("b", SeriesStyle::kBand);  // no low and high
    band.x = {1.0, 2.0};
    band.y = {1.0, 2.0};
    FigureSeries empty = Series("", SeriesStyle::kBars);
    panel.series = {short_y, band, empty};
    figure.panels = {panel, FigurePanel()};
    FigureView view;
    view.SetFigure(figure);
    QCOMPARE(view.panel_count(), 2);
    QCOMPARE(Panel(view, 0)->series_named("a")->count(), 2);
    QCOMPARE(Panel(view, 0)->series_named("b")->count(), 0);
    QCOMPARE(FigureView::ExportSize(2, 0), FigureView::ExportSize(2, 1));
    QTemporaryDir dir;
    QString error;
    QVERIFY2(ExportFigure(figure, dir.path(), &error, 1.0), qPrintable(error));
  }

  void ExportWritesFourValidFiles() {
    const FigureData figure = SampleFigure();
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("new/figures"));  // created
    QString error;
    QVERIFY2(ExportFigure(figure, out, &error), qPrintable(error));

    const QSize size = FigureView::ExportSize(6, 3);
    QCOMPARE(size, QSize(3 * 480, 2 * 320 + 40));
    QImage image;
    QVERIFY(image.load(out + QStringLiteral("/fig-test.png"), "PNG"));
    QCOMPARE(image.size(), size * bps::widgets::kPngScale);
    // Not a blank page.
    const QRgb corner = image.pixel(0, 0);
    int differing = 0;
    for (int y = 0; y < image.height(); y += 11) {
      for (int x = 0; x < image.width(); x += 11) differing += image.pixel(x, y) != corner;
    }
    QVERIFY(differing > 100);

    const QByteArray svg = ReadAll(out + QStringLiteral("/fig-test.svg"));
    QXmlStreamReader xml(svg);
    QString root;
    while (!xml.atEnd()) {
      xml.readNext();
      if (xml.isStartElement() && root.isEmpty()) root = xml.name().toString();
    }
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    QCOMPARE(root, QStringLiteral("svg"));
    QVERIFY(svg.contains("e_x [mm]"));  // axis titles are text

    const QByteArray pdf = ReadAll(out + QStringLiteral("/fig-test.pdf"));
    QVERIFY(pdf.startsWith("%PDF-"));
    QVERIFY(pdf.size() > 10000);  // six charts, not an empty page

    // The CSV: every point of every series (not the decimated ones), the same doubles.
    const QStringList lines =
        QString::fromUtf8(ReadAll(out + QStringLiteral("/fig-test.csv"))).split(u'\n', Qt::SkipEmptyParts);
    QVERIFY(!lines.isEmpty());
    QCOMPARE(lines.front(), QStringLiteral(
                                "panel,panel_title,series,style,x_quantity,x_unit,x,y_quantity,"
                                "y_unit,y,low,high"));
    int row = 1;
    for (std::size_t p = 0; p < figure.panels.size(); ++p) {
      const FigurePanel& panel = figure.panels[p];
      for (const FigureSeries& series : panel.series) {
        for (std::size_t i = 0; i < series.x.size(); ++i, ++row) {
          QVERIFY(row < lines.size());
          const QStringList fields = SplitCsvLine(lines[row]);
          QCOMPARE(fields.size(), 12);
          QCOMPARE(fields[0].toInt(), static_cast<int>(p + 1));
          QCOMPARE(fields[1], QString::fromStdString(panel.title));
          QCOMPARE(fields[2], QString::fromStdString(series.name));
          QCOMPARE(fields[8], QString::fromStdString(panel.y.unit));  // SI, not mm
          const double x = std::strtod(fields[6].toUtf8().constData(), nullptr);
          const double y = std::strtod(fields[9].toUtf8().constData(), nullptr);
          QVERIFY2(SameDouble(x, series.x[i]) && SameDouble(y, series.y[i]),
                   qPrintable(lines[row]));
          if (series.style == SeriesStyle::kBand) {
            QVERIFY(SameDouble(std::strtod(fields[10].toUtf8().constData(), nullptr),
                               series.low[i]));
            QVERIFY(SameDouble(std::strtod(fields[11].toUtf8().constData(), nullptr),
                               series.high[i]));
          } else {
            QVERIFY(fields[10].isEmpty() && fields[11].isEmpty());
          }
        }
      }
    }
    QCOMPARE(row, lines.size());  // and nothing else
  }

  void PngScaleIsHonoured() {
    FigureData figure = SampleFigure();
    figure.panels.resize(2);
    QTemporaryDir dir;
    QString error;
    QVERIFY2(ExportFigure(figure, dir.path(), &error, 1.0), qPrintable(error));
    QImage image(dir.filePath(QStringLiteral("fig-test.png")));
    QCOMPARE(image.size(), FigureView::ExportSize(2, 3));
    QVERIFY(!ExportFigure(figure, dir.filePath(QStringLiteral("zero")), &error, 0.0));
    QVERIFY(error.contains(QStringLiteral("scale")));
  }

  void ExportDoesNotEndTheApplication() {
    // ExportFigure lays its view out in a window that never appears; that window's going
    // must not count as the user closing the last window, or a headless run (nothing else
    // on screen) would quit. Qt decides that only inside exec(), so the export runs there;
    // a timer started after it ends the loop with 7, an automatic quit would end it with 0.
    QObject context;
    QTemporaryDir dir;
    QString error;
    bool exported = false;
    QTimer::singleShot(0, &context, [&] {
      exported = ExportFigure(SampleFigure(), dir.path(), &error, 1.0);
      QTimer::singleShot(200, &context, [] { QCoreApplication::exit(7); });
    });
    QCOMPARE(QCoreApplication::exec(), 7);
    QVERIFY2(exported, qPrintable(error));
  }

  void UnwritablePlacesAreReportedAndLeaveNoFile() {
    const FigureData figure = SampleFigure();
    QTemporaryDir dir;
    // A regular file where the directory should be: it cannot be created (this also holds
    // for root, whom a read-only directory would not stop).
    QFile blocker(dir.filePath(QStringLiteral("blocker")));
    QVERIFY(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    const QString under_file = dir.filePath(QStringLiteral("blocker/figures"));
    QString error;
    QVERIFY(!ExportFigure(figure, under_file, &error));
    QVERIFY2(error.contains(under_file), qPrintable(error));
    QVERIFY(!QFileInfo::exists(under_file));

    // The CSV's name taken by a directory: the PNG, SVG and PDF written before it are
    // removed again, and the message names the CSV.
    const QString out = dir.filePath(QStringLiteral("out"));
    QVERIFY(QDir().mkpath(out + QStringLiteral("/fig-test.csv")));
    error.clear();
    QVERIFY(!ExportFigure(figure, out, &error));
    QVERIFY2(error.contains(out + QStringLiteral("/fig-test.csv")), qPrintable(error));
    QCOMPARE(QDir(out).entryList(QDir::Files | QDir::NoDotAndDotDot), QStringList());

    // An id that is not a file name.
    FigureData escaping = figure;
    escaping.id = "../fig";
    QVERIFY(!ExportFigure(escaping, out, &error));
    QVERIFY(error.contains(QStringLiteral("../fig")));
    escaping.id.clear();
    QVERIFY(!ExportFigure(escaping, out, &error));
    QCOMPARE(QDir(out).entryList(QDir::Files | QDir::NoDotAndDotDot), QStringList());
  }
};

QTEST_MAIN(FigureViewTest)
#include "figure_view_test.moc"
