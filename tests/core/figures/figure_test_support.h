#pragma once
// Helpers of the figure tests: a figure run to its end, and a figure's CSV (WriteFigureCsv)
// read back, so that the tests compare the very numbers a reader of the CSV gets.
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "figures/figure_catalog.h"
#include "figures/figure_data.h"
#include "figures/figure_run.h"

namespace bps::testing {

/// The catalogue's figure `id`, run to its end with `runs` runs and `fraction` of the
/// iterations.
inline std::unique_ptr<FigureRun> RunFigure(const std::string& id, int runs, double fraction) {
  const FigureSpec* spec = FindFigure(id);
  if (spec == nullptr) throw std::invalid_argument("no figure " + id);
  FigureOptions options;
  options.runs = runs;
  options.iteration_fraction = fraction;
  auto run = std::make_unique<FigureRun>(*spec, options);
  while (!run->done()) run->Step();
  return run;
}

/// Run 1 of entry `entry` of a finished figure run; std::runtime_error when it has none.
inline const FigureRunRecord& FirstRun(const FigureRun& run, int entry) {
  for (const FigureRunRecord& record : run.records()) {
    if (record.run.entry == entry && record.run.run == 1) return record;
  }
  throw std::runtime_error("no run 1 of entry " + std::to_string(entry));
}

/// One series of a figure's CSV: its rows' numbers.
struct CsvSeries {
  std::string style;
  std::string x_quantity, x_unit, y_quantity, y_unit;
  std::vector<double> x, y, low, high;  // low and high: NaN where the field is empty
};

/// Splits a CSV line; fields quoted with '"' may hold commas and doubled quotes.
inline std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

/// The figure's CSV (WriteFigureCsv) as text.
inline std::string FigureCsvText(const FigureData& figure) {
  std::FILE* file = std::tmpfile();
  if (file == nullptr) throw std::runtime_error("no temporary file");
  WriteFigureCsv(file, figure);
  std::rewind(file);
  std::string text;
  char buffer[4096];
  std::size_t read = 0;
  while ((read = std::fread(buffer, 1, sizeof buffer, file)) > 0) text.append(buffer, read);
  std::fclose(file);
  return text;
}

inline double CsvNumber(const std::string& field) {
  if (field.empty()) return std::numeric_limits<double>::quiet_NaN();
  return std::strtod(field.c_str(), nullptr);
}

/// The rows of panel `panel` (0-based) and series `name`, read back from the figure's CSV.
inline CsvSeries ReadCsvSeries(const FigureData& figure, int panel, const std::string& name) {
  const std::string text = FigureCsvText(figure);
  CsvSeries series;
  std::size_t start = text.find('\n') + 1;  // past the header
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    const std::vector<std::string> f = SplitCsvLine(text.substr(start, end - start));
    start = end == std::string::npos ? text.size() : end + 1;
    if (f.size() != 12) throw std::runtime_error("a CSV row without 12 fields");
    if (std::stoi(f[0]) != panel + 1 || f[2] != name) continue;
    series.style = f[3];
    series.x_quantity = f[4];
    series.x_unit = f[5];
    series.y_quantity = f[7];
    series.y_unit = f[8];
    series.x.push_back(CsvNumber(f[6]));
    series.y.push_back(CsvNumber(f[9]));
    series.low.push_back(CsvNumber(f[10]));
    series.high.push_back(CsvNumber(f[11]));
  }
  return series;
}

/// The series `name` of panel `panel`; throws when there is none.
inline const FigureSeries& SeriesNamed(const FigurePanel& panel, const std::string& name) {
  for (const FigureSeries& series : panel.series) {
    if (series.name == name) return series;
  }
  throw std::runtime_error("no series " + name);
}

}  // namespace bps::testing
