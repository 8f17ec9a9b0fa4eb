#pragma once
/// Comma-separated output for samples, estimates and time responses: a header line, then rows of
/// integers and doubles. Doubles are written with %.17g, enough digits to read back the exact
/// same double (non-finite values as "nan", "inf", "-inf").

#include <cstdio>
#include <string>
#include <vector>

namespace bps {

class CsvWriter {
 public:
  /// Writes to `file`, which the caller owns (usually AtomicOutputFile::file()).
  explicit CsvWriter(std::FILE* file) : file_(file) {}

  void Header(const std::vector<std::string>& columns);
  CsvWriter& Int(long long value);
  CsvWriter& Double(double value);
  /// A text field, quoted (RFC 4180) only when it holds a comma, a quote or a line break.
  CsvWriter& Text(const std::string& value);
  /// Ends the current row with '\n'.
  void EndRow();

 private:
  void Separator();

  std::FILE* file_;
  bool row_started_ = false;
};

}  // namespace bps
