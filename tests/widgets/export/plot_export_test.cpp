// ExportChart: a plot written as PNG, SVG and PDF gives valid, non-empty files, and a path that
// cannot be written is reported, not ignored.

#include <cmath>
#include <vector>

#include <QDir>
#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QtTest>

#include "export/plot_export.h"
#include "plots/trace_plot.h"

using bps::widgets::ExportChart;
using bps::widgets::TracePlot;

namespace {

QByteArray ReadAll(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  return file.readAll();
}

}  // namespace

class PlotExportTest : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    plot_ = std::make_unique<TracePlot>();
    plot_->SetParameter("k_phi", "N/rad");
    std::vector<double> values(2000);
    for (int i = 0; i < 2000; ++i) values[i] = std::sin(0.01 * i);
    plot_->SetBurnIn(500);
    plot_->SetData(values.data(), 2000, 0);
    plot_->resize(600, 400);
    plot_->show();
    QVERIFY(QTest::qWaitForWindowExposed(plot_.get()));
  }

  void cleanup() { plot_.reset(); }

  void PngLoadsAtTheRenderScale() {
    const QString path = dir_.filePath("trace.png");
    QString error;
    QVERIFY2(ExportChart(plot_.get(), path, &error), qPrintable(error));
    QImage image;
    QVERIFY(image.load(path, "PNG"));
    QCOMPARE(image.width(), static_cast<int>(600 * bps::widgets::kPngScale));
    QCOMPARE(image.height(), static_cast<int>(400 * bps::widgets::kPngScale));
    // Not a blank page: the chart drew something other than its background colour.
    const QRgb corner = image.pixel(0, 0);
    bool drawn = false;
    for (int y = 0; y < image.height() && !drawn; y += 7) {
      for (int x = 0; x < image.width() && !drawn; x += 7) drawn = image.pixel(x, y) != corner;
    }
    QVERIFY(drawn);
  }

  void PngScaleCanBeChosen() {
    // The README's gallery renders at 1; the default stays kPngScale (above).
    const QString path = dir_.filePath("scaled.png");
    QString error;
    QVERIFY2(ExportChart(plot_.get(), path, &error, 1.0), qPrintable(error));
    QCOMPARE(QImage(path).size(), QSize(600, 400));
    QVERIFY2(ExportChart(plot_.get(), path, &error, 1.5), qPrintable(error));
    QCOMPARE(QImage(path).size(), QSize(900, 600));
    for (const double bad : {0.0, -2.0, std::nan(""), 1e6}) {
      const QString bad_path = dir_.filePath("bad.png");
      error.clear();
      QVERIFY(!ExportChart(plot_.get(), bad_path, &error, bad));
      QVERIFY2(error.contains(QStringLiteral("scale")), qPrintable(error));
      QVERIFY(!QFile::exists(bad_path));
    }
  }

  void SvgIsXmlWithAnSvgRoot() {
    const QString path = dir_.filePath("trace.SVG");  // the extension's case does not matter
    QString error;
    QVERIFY2(ExportChart(plot_.get(), path, &error), qPrintable(error));
    const QByteArray svg = ReadAll(path);
    QVERIFY(svg.size() > 1000);
    QVERIFY(svg.contains("<svg"));
    QXmlStreamReader xml(svg);
    QString root;
    while (!xml.atEnd()) {
      xml.readNext();
      if (xml.isStartElement() && root.isEmpty()) root = xml.name().toString();
    }
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    QCOMPARE(root, QStringLiteral("svg"));
    QVERIFY(svg.contains("k_phi"));  // the title is text, not pixels
  }

  void PdfHasAPdfHeaderAndEnd() {
    const QString path = dir_.filePath("trace.pdf");
    QString error;
    QVERIFY2(ExportChart(plot_.get(), path, &error), qPrintable(error));
    const QByteArray pdf = ReadAll(path);
    QVERIFY(pdf.size() > 1000);
    QVERIFY(pdf.startsWith("%PDF-"));
    QVERIFY(pdf.trimmed().endsWith("%%EOF"));
  }

  void HiddenWidgetIsExportedAtADefaultSize() {
    TracePlot hidden;  // never shown, never resized
    const std::vector<double> values = {1.0, 3.0, 2.0};
    hidden.SetData(values.data(), 3, 0);
    const QString path = dir_.filePath("hidden.png");
    QVERIFY(ExportChart(&hidden, path));
    QImage image(path);
    QVERIFY(image.width() >= 200 * bps::widgets::kPngScale);
  }

  void FailuresAreReported() {
    QString error;
    QVERIFY(!ExportChart(plot_.get(), dir_.filePath("no/such/dir/trace.png"), &error));
    QVERIFY(!error.isEmpty());
    QVERIFY(!QFile::exists(dir_.filePath("no/such/dir/trace.png")));
    error.clear();
    QVERIFY(!ExportChart(plot_.get(), dir_.filePath("trace.bmp"), &error));
    QVERIFY(error.contains(QStringLiteral(".png")));
    QVERIFY(!QFile::exists(dir_.filePath("trace.bmp")));
    error.clear();
    QVERIFY(!ExportChart(nullptr, dir_.filePath("x.png"), &error));
    QVERIFY(!error.isEmpty());
  }

 private:
  QTemporaryDir dir_;
  std::unique_ptr<TracePlot> plot_;
};

QTEST_MAIN(PlotExportTest)
#include "plot_export_test.moc"
