#include "experiment/json/json_document.h"

#include <cstdint>
#include <vector>

#include "experiment/experiment.h"

namespace bps::internal {

namespace {

// An experiment nests four levels at most (algorithm.proposal_cov[i][j]). The cap keeps a
// hostile "[[[[...]]]]" from recursing through nlohmann's copy and our reader.
constexpr std::size_t kMaxDepth = 64;

// Builds the document through nlohmann's SAX interface rather than Json::parse, because the
// DOM parser reports neither where a number overflowed nor duplicate keys (it keeps one value
// silently), and we want both with the JSON path.
class DocumentBuilder {
 public:
  explicit DocumentBuilder(Json& root) : root_(root) {}

  bool null() { return Insert(nullptr); }
  bool boolean(bool value) { return Insert(value); }
  bool number_integer(std::int64_t value) { return Insert(value); }
  bool number_unsigned(std::uint64_t value) { return Insert(value); }
  bool number_float(double value, const std::string&) { return Insert(value); }
  bool string(std::string& value) { return Insert(value); }
  bool binary(Json::binary_t& value) { return Insert(Json::binary(value)); }

  bool start_object(std::size_t) { return Open(Json::object()); }
  bool start_array(std::size_t) { return Open(Json::array()); }
  bool end_object() { return Close(); }
  bool end_array() { return Close(); }

  bool key(std::string& key) {
    Frame& top = frames_.back();
    if (top.container->contains(key)) {
      error_path_ = PathOf(frames_.size() - 1);
      error_problem_ = "duplicate key '" + key + "'";
      return false;
    }
    top.key = key;
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const Json::exception& error) {
    if (error.id == 406) {
      // out_of_range.406: the lexer read a number that strtod turned into +-inf.
      error_path_ = PathOf(frames_.size());
      error_problem_ = "number '" + last_token + "' is outside the range of a double";
      return false;
    }
    const std::string message = error.what();
    const std::string marker = "parse error at ";
    const std::size_t at = message.find(marker);
    error_path_.clear();
    if (at != std::string::npos) {
      error_problem_ = "malformed JSON at " + message.substr(at + marker.size());
    } else {
      error_problem_ =
          "malformed JSON at byte " + std::to_string(position) + ": " + message;
    }
    return false;
  }

  const std::string& error_path() const { return error_path_; }
  const std::string& error_problem() const { return error_problem_; }

 private:
  struct Frame {
    Json* container;  // an open object or array inside root_
    std::string key;  // objects: the key whose value comes next
  };

  // The path of the position inside the first `depth` open containers. In an array the
  // position is its last element when a child container is open in it, else the next one.
  std::string PathOf(std::size_t depth) const {
    std::string path;
    for (std::size_t i = 0; i < depth; ++i) {
      const Frame& frame = frames_[i];
      if (frame.container->is_object()) {
        path = JoinPath(path, frame.key);
        continue;
      }
      const bool child_open = i + 1 < frames_.size();
      path = IndexPath(path, frame.container->size() - (child_open ? 1 : 0));
    }
    return path;
  }

  Json* Place(Json value) {
    if (frames_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Json& top = *frames_.back().container;
    if (top.is_array()) {
      top.push_back(std::move(value));
      return &top.back();
    }
    Json& slot = top[frames_.back().key];
    slot = std::move(value);
    // A parent is not touched while its child is open, so this pointer stays valid.
    return &slot;
  }

  bool Insert(Json value) {
    Place(std::move(value));
    return true;
  }
  bool Open(Json container) {
    if (frames_.size() >= kMaxDepth) {
      error_path_ = PathOf(frames_.size());
      error_problem_ = "nested deeper than " + std::to_string(kMaxDepth) +
                       " levels (no experiment field is)";
      return false;
    }
    frames_.push_back({Place(std::move(container)), {}});
    return true;
  }
  bool Close() {
    frames_.pop_back();
    return true;
  }

  Json& root_;
  std::vector<Frame> frames_;
  std::string error_path_;
  std::string error_problem_;
};

std::string Scalar(const Json& json) {
  // Replace invalid UTF-8 rather than throw: a name set in code may hold anything.
  return json.dump(-1, ' ', false, Json::error_handler_t::replace);
}

void Print(const Json& json, int indent, std::string& out) {
  const std::string inner(indent + 2, ' ');
  if (json.is_object()) {
    if (json.empty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    std::size_t i = 0;
    for (const auto& [key, value] : json.items()) {
      out += inner + Scalar(Json(key)) + ": ";
      Print(value, indent + 2, out);
      out += ++i < json.size() ? ",\n" : "\n";
    }
    out += std::string(indent, ' ') + "}";
    return;
  }
  if (json.is_array()) {
    bool flat = true;
    for (const Json& element : json) flat = flat && !element.is_structured();
    if (flat) {
      out += "[";
      for (std::size_t i = 0; i < json.size(); ++i) {
        out += (i > 0 ? ", " : "") + Scalar(json[i]);
      }
      out += "]";
      return;
    }
    out += "[\n";
    for (std::size_t i = 0; i < json.size(); ++i) {
      out += inner;
      Print(json[i], indent + 2, out);
      out += i + 1 < json.size() ? ",\n" : "\n";
    }
    out += std::string(indent, ' ') + "]";
    return;
  }
  out += Scalar(json);
}

}  // namespace

Json ParseJsonDocument(const std::string& text) {
  Json root;
  DocumentBuilder builder(root);
  bool ok = false;
  try {
    ok = Json::sax_parse(text, &builder);
  } catch (const Json::exception& error) {
    // The SAX parser reports through parse_error(); this is a last guard (e.g. invalid
    // UTF-8 handling in a future version).
    throw ExperimentError("", std::string("malformed JSON: ") + error.what());
  }
  if (!ok) throw ExperimentError(builder.error_path(), builder.error_problem());
  return root;
}

std::string PrettyPrint(const Json& json) {
  std::string out;
  Print(json, 0, out);
  out += "\n";
  return out;
}

std::string JoinPath(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string IndexPath(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

}  // namespace bps::internal
