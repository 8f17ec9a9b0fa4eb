#include "experiment/types/number_fields.h"

#include <cmath>

#include "experiment/json/value_checks.h"

namespace bps::internal {

std::string KeyOf(const OptionEntry& row) {
  const std::string path = row.path;
  return path.substr(path.rfind('.') + 1);
}

void CheckInRange(double value, const OptionEntry& row, const std::string& path) {
  const bool has_minimum = !std::isnan(row.minimum);
  const bool has_maximum = !std::isnan(row.maximum);
  // The ranges the schema uses, each with the message its check has always given.
  if (has_minimum && row.minimum == 0.0 && row.exclusive_minimum && has_maximum &&
      row.maximum == 1.0) {
    CheckUnitInterval(value, path);
  } else if (has_minimum && row.minimum == 0.0 && row.exclusive_minimum) {
    CheckPositive(value, path);
  } else if (has_minimum && row.minimum == 0.0) {
    CheckNonNegative(value, path);
  } else {
    CheckFiniteNumber(value, path);
  }
}

void CheckInRange(int value, const OptionEntry& row, const std::string& path) {
  CheckAtLeast(value, std::isnan(row.minimum) ? 0 : static_cast<int>(row.minimum), path);
}

}  // namespace bps::internal
