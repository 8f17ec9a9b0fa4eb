#include "io/csv_writer.h"

namespace bps {

void CsvWriter::Header(const std::vector<std::string>& columns) {
  for (const std::string& column : columns) {
    Separator();
    std::fputs(column.c_str(), file_);
  }
  EndRow();
}

CsvWriter& CsvWriter::Int(long long value) {
  Separator();
  std::fprintf(file_, "%lld", value);
  return *this;
}

CsvWriter& CsvWriter::Double(double value) {
  Separator();
  std::fprintf(file_, "%.17g", value);
  return *this;
}

CsvWriter& CsvWriter::Text(const std::string& value) {
  Separator();
  if (value.find_first_of(",\"\r\n") == std::string::npos) {
    std::fputs(value.c_str(), file_);
    return *this;
  }
  std::fputc('"', file_);
  for (const char c : value) {
    if (c == '"') std::fputc('"', file_);
    std::fputc(c, file_);
  }
  std::fputc('"', file_);
  return *this;
}

void CsvWriter::EndRow() {
  std::fputc('\n', file_);
  row_started_ = false;
}

void CsvWriter::Separator() {
  if (row_started_) std::fputc(',', file_);
  row_started_ = true;
}

}  // namespace bps
