#include "experiment/run/report_text.h"

#include <cstdarg>
#include <cstdio>

namespace bps::internal {

std::string Format(const char* format, ...) {
  char buffer[512];
  std::va_list arguments;
  va_start(arguments, format);
  std::vsnprintf(buffer, sizeof buffer, format, arguments);
  va_end(arguments);
  return buffer;
}

std::vector<double> ToStdVector(const Eigen::VectorXd& vector) {
  return std::vector<double>(vector.data(), vector.data() + vector.size());
}

}  // namespace bps::internal
