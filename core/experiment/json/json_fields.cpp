#include "experiment/json/json_fields.h"

#include <charconv>
#include <cmath>
#include <limits>

#include "experiment/experiment.h"

namespace bps::internal {

namespace {

[[noreturn]] void Fail(const std::string& path, const std::string& problem) {
  throw ExperimentError(path, problem);
}

std::string IntRangeProblem(const Json& json) {
  return "must be an integer between " + std::to_string(std::numeric_limits<int>::min()) +
         " and " + std::to_string(std::numeric_limits<int>::max()) + ", got " + Describe(json);
}

}  // namespace

std::string FormatNumber(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string Describe(const Json& json) {
  switch (json.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return json.get<bool>() ? "true" : "false";
    case Json::value_t::string: {
      std::string text = json.dump(-1, ' ', false, Json::error_handler_t::replace);
      if (text.size() > 40) {
        std::size_t cut = 36;
        while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
        text = text.substr(0, cut) + "...\"";  // cut on a UTF-8 character boundary
      }
      return "the string " + text;
    }
    case Json::value_t::number_integer: return std::to_string(json.get<std::int64_t>());
    case Json::value_t::number_unsigned: return std::to_string(json.get<std::uint64_t>());
    case Json::value_t::number_float: return FormatNumber(json.get<double>());
    case Json::value_t::array: return "an array of " + std::to_string(json.size()) + " elements";
    case Json::value_t::object: return "an object";
    default: return "a binary value";
  }
}

ObjectFields::ObjectFields(const Json& json, std::string path)
    : json_(json), path_(std::move(path)) {
  if (!json_.is_object()) {
    Fail(path_, "expected an object ({...}), got " + Describe(json_));
  }
}

const Json* ObjectFields::Find(const std::string& key) const {
  const auto it = json_.find(key);
  return it == json_.end() ? nullptr : &*it;
}

const Json& ObjectFields::Require(const std::string& key, const std::string& why) const {
  const Json* value = Find(key);
  if (value == nullptr) Fail(PathOf(key), why);
  return *value;
}

void ObjectFields::RejectUnknownKeys(const std::vector<std::string>& allowed,
                                     const std::string& context) const {
  for (const auto& [key, value] : json_.items()) {
    bool known = false;
    for (const std::string& name : allowed) known = known || key == name;
    if (known) continue;
    std::string list;
    for (const std::string& name : allowed) list += (list.empty() ? "" : ", ") + name;
    Fail(path_, "unknown key '" + key + "'" + (context.empty() ? "" : " " + context) +
                    " (allowed: " + list + ")");
  }
}

std::string ReadString(const Json& json, const std::string& path) {
  if (!json.is_string()) Fail(path, "expected a string, got " + Describe(json));
  return json.get<std::string>();
}

double ReadNumber(const Json& json, const std::string& path) {
  if (!json.is_number()) Fail(path, "expected a finite number, got " + Describe(json));
  const double value = json.get<double>();
  // The parser rejects overflowing literals; this guards documents built in code.
  if (!std::isfinite(value)) Fail(path, "expected a finite number, got " + Describe(json));
  return value;
}

int ReadInt(const Json& json, const std::string& path) {
  if (json.is_number_integer()) {
    // number_unsigned counts as integer too; compare in the wider type first.
    if (json.is_number_unsigned()) {
      if (json.get<std::uint64_t>() <= std::numeric_limits<int>::max()) {
        return static_cast<int>(json.get<std::uint64_t>());
      }
    } else {
      const std::int64_t value = json.get<std::int64_t>();
      if (value >= std::numeric_limits<int>::min() && value <= std::numeric_limits<int>::max()) {
        return static_cast<int>(value);
      }
    }
    Fail(path, IntRangeProblem(json));
  }
  if (json.is_number_float()) {
    const double value = json.get<double>();
    if (value != std::floor(value)) Fail(path, "must be an integer, got " + Describe(json));
    if (std::abs(value) > std::numeric_limits<int>::max()) {
      Fail(path, IntRangeProblem(json));
    }
    return static_cast<int>(value);
  }
  Fail(path, "expected an integer, got " + Describe(json));
}

std::uint64_t ReadUnsigned(const Json& json, const std::string& path) {
  const std::string problem = "must be a non-negative integer, got " + Describe(json);
  if (json.is_number_unsigned()) return json.get<std::uint64_t>();
  if (json.is_number_integer()) Fail(path, problem);  // a negative integer
  if (json.is_number_float()) {
    const double value = json.get<double>();
    // 2^64 is exactly representable; every integral double below it converts exactly.
    if (value >= 0.0 && value == std::floor(value) && value < 18446744073709551616.0) {
      return static_cast<std::uint64_t>(value);
    }
    Fail(path, problem);
  }
  Fail(path, "expected a non-negative integer, got " + Describe(json));
}

std::vector<double> ReadNumbers(const Json& json, const std::string& path) {
  if (!json.is_array()) Fail(path, "expected an array of numbers, got " + Describe(json));
  std::vector<double> values;
  values.reserve(json.size());
  for (std::size_t i = 0; i < json.size(); ++i) {
    values.push_back(ReadNumber(json[i], IndexPath(path, i)));
  }
  return values;
}

Eigen::VectorXd ReadVector(const Json& json, const std::string& path) {
  const std::vector<double> values = ReadNumbers(json, path);
  return Eigen::Map<const Eigen::VectorXd>(values.data(),
                                           static_cast<Eigen::Index>(values.size()));
}

Eigen::MatrixXd ReadMatrix(const Json& json, const std::string& path) {
  if (!json.is_array()) {
    Fail(path, "expected a matrix (an array of rows), got " + Describe(json));
  }
  const std::size_t rows = json.size();
  std::size_t cols = 0;
  for (std::size_t i = 0; i < rows; ++i) {
    const Json& row = json[i];
    if (!row.is_array()) {
      Fail(IndexPath(path, i), "expected a matrix row (an array of numbers), got " + Describe(row));
    }
    if (i == 0) cols = row.size();
    if (row.size() != cols) {
      Fail(path, "rows have different lengths: row 0 has " + std::to_string(cols) +
                     " numbers, row " + std::to_string(i) + " has " + std::to_string(row.size()));
    }
  }
  Eigen::MatrixXd matrix(rows, cols);
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t j = 0; j < cols; ++j) {
      matrix(i, j) = ReadNumber(json[i][j], IndexPath(IndexPath(path, i), j));
    }
  }
  return matrix;
}

Json VectorToJson(const Eigen::VectorXd& vector) {
  Json json = Json::array();
  for (Eigen::Index i = 0; i < vector.size(); ++i) json.push_back(vector[i]);
  return json;
}

Json MatrixToJson(const Eigen::MatrixXd& matrix) {
  Json json = Json::array();
  for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
    Json row = Json::array();
    for (Eigen::Index j = 0; j < matrix.cols(); ++j) row.push_back(matrix(i, j));
    json.push_back(std::move(row));
  }
  return json;
}

}  // namespace bps::internal
