#pragma once
/// An output directory that a failed or interrupted command does not leave behind.

#include <string>

namespace bps::cli {

/// Creates `path` (and missing parents) if it does not exist; remembers whether it did, and
/// removes it again on destruction, if still empty, unless Keep() was called. `field` names
/// the option in errors ("--out"). Throws UsageError when `path` exists and is not a
/// directory, std::runtime_error when it cannot be created.
class OutputDirectory {
 public:
  explicit OutputDirectory(std::string path, const std::string& field = "--out");
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  void Keep() { keep_ = true; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  bool created_ = false;
  bool keep_ = false;
};

}  // namespace bps::cli
