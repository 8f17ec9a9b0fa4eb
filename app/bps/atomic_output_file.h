#pragma once
/// An output file that appears under its final name only when it is complete.
///
/// The data go to a hidden temporary file in the same directory (".NAME.tmp-PID"); Commit()
/// flushes, closes and renames it into place (rename(2) within one directory is atomic). If the
/// object is destroyed without Commit() -- an error, an exception, Ctrl-C -- the temporary file
/// is deleted, so a failed run never leaves a partial file that looks complete.

#include <cstdio>
#include <string>

namespace bps::cli {

class AtomicOutputFile {
 public:
  /// Opens the temporary file next to `path`. The directory must exist. Throws
  /// std::runtime_error naming `path` when it cannot be created.
  explicit AtomicOutputFile(std::string path);
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  /// The open temporary file, for fprintf and fwrite.
  std::FILE* file() { return file_; }
  void Write(const std::string& text);

  /// Flushes, closes and renames to the final path. Throws std::runtime_error on any write
  /// error (e.g. a full disk), leaving no file behind.
  void Commit();

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string temporary_path_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

}  // namespace bps::cli
