#include "figures/figure_data.h"

#include "figures/display_unit.h"
#include "io/csv_writer.h"

namespace bps {

std::string FigureAxis::Label() const { return AxisLabel(quantity, display_unit); }

const char* SeriesStyleName(SeriesStyle style) {
  switch (style) {
    case SeriesStyle::kLine:
      return "line";
    case SeriesStyle::kBand:
      return "band";
    case SeriesStyle::kDashed:
      return "dashed";
    case SeriesStyle::kScatter:
      return "scatter";
    case SeriesStyle::kBars:
      return "bars";
  }
  return "line";
}

void WriteFigureCsv(std::FILE* file, const FigureData& figure) {
  CsvWriter csv(file);
  csv.Header({"panel", "panel_title", "series", "style", "x_quantity", "x_unit", "x",
              "y_quantity", "y_unit", "y", "low", "high"});
  for (std::size_t p = 0; p < figure.panels.size(); ++p) {
    const FigurePanel& panel = figure.panels[p];
    for (const FigureSeries& series : panel.series) {
      const bool band = series.style == SeriesStyle::kBand;
      for (std::size_t i = 0; i < series.x.size() && i < series.y.size(); ++i) {
        csv.Int(static_cast<long long>(p + 1))
            .Text(panel.title)
            .Text(series.name)
            .Text(SeriesStyleName(series.style))
            .Text(panel.x.quantity)
            .Text(panel.x.unit)
            .Double(series.x[i])
            .Text(panel.y.quantity)
            .Text(panel.y.unit)
            .Double(series.y[i]);
        if (band && i < series.low.size() && i < series.high.size()) {
          csv.Double(series.low[i]).Double(series.high[i]);
        } else {
          csv.Text("").Text("");
        }
        csv.EndRow();
      }
    }
  }
}

}  // namespace bps
