#pragma once
/// Internal to the experiment layer: JSON text to a document and back, with every failure
/// reported as an ExperimentError that names the JSON path. Only core/experiment/*.cpp include
/// this header (nlohmann-json is a private dependency of bps_core).

#include <string>

#include <nlohmann/json.hpp>

namespace bps::internal {

/// Keeps the keys in file order, so that a written experiment reads in a sensible order.
using Json = nlohmann::ordered_json;

/// Parses `text` strictly (one value, nothing after it). Throws ExperimentError:
///   ("", "malformed JSON at line L, column C: ...") for a syntax error;
///   (path, "number '1e400' is outside the range of a double") for an overflow;
///   (path, "duplicate key 'Q'") where path names the object holding the key twice.
Json ParseJsonDocument(const std::string& text);

/// Pretty-prints with an indent of 2, keeping arrays of scalars (a vector, a matrix row) on one
/// line so that matrices read as matrices. Doubles are written so that they read back exactly.
std::string PrettyPrint(const Json& json);

/// "plant" + "A" = "plant.A"; "" + "plant" = "plant".
std::string JoinPath(const std::string& path, const std::string& key);
/// "plant.A" + 1 = "plant.A[1]".
std::string IndexPath(const std::string& path, std::size_t index);

}  // namespace bps::internal
