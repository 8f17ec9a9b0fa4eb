#pragma once
/// Internal to the experiment layer: typed reads of JSON values that throw ExperimentError with
/// the value's JSON path, e.g. ("plant.A[1][0]", "expected a finite number, got null").

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "experiment/json/json_document.h"

namespace bps::internal {

/// A short human description of a value for messages: null, true, "abc" (quoted), 2.5,
/// an array, an object.
std::string Describe(const Json& json);

/// The members of one JSON object. Construction throws unless `json` is an object;
/// RejectUnknownKeys() throws (path, "unknown key 'Qq' (allowed: ...)").
class ObjectFields {
 public:
  ObjectFields(const Json& json, std::string path);

  /// The value of `key`, or nullptr when absent.
  const Json* Find(const std::string& key) const;
  /// The value of `key`; throws (path.key, "required ...") when absent.
  const Json& Require(const std::string& key, const std::string& why = "required") const;
  /// `context`, when given, follows the key in the message: "unknown key 'particles' for type
  /// 'enac' (allowed: ...)".
  void RejectUnknownKeys(const std::vector<std::string>& allowed,
                         const std::string& context = "") const;
  /// The path of a member: path.key.
  std::string PathOf(const std::string& key) const { return JoinPath(path_, key); }
  const std::string& path() const { return path_; }

 private:
  const Json& json_;
  std::string path_;
};

std::string ReadString(const Json& json, const std::string& path);
/// A finite double (JSON integers included).
double ReadNumber(const Json& json, const std::string& path);
/// An integral number in int range ("5000", "5e3" and "5000.0" all read as 5000); range limits
/// beyond that are the validator's.
int ReadInt(const Json& json, const std::string& path);
/// A non-negative integer up to 2^64 - 1.
std::uint64_t ReadUnsigned(const Json& json, const std::string& path);
/// An array of finite numbers.
Eigen::VectorXd ReadVector(const Json& json, const std::string& path);
std::vector<double> ReadNumbers(const Json& json, const std::string& path);
/// An array of rows of equal length, each an array of finite numbers; [] is 0x0.
Eigen::MatrixXd ReadMatrix(const Json& json, const std::string& path);

Json VectorToJson(const Eigen::VectorXd& vector);
Json MatrixToJson(const Eigen::MatrixXd& matrix);

/// Shortest text that reads back as `value` ("0.1", "1e-08", "nan").
std::string FormatNumber(double value);

}  // namespace bps::internal
