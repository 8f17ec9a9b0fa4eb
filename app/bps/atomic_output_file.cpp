#include "atomic_output_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <utility>

namespace bps::cli {

namespace {

std::string ErrnoMessage() { return std::strerror(errno); }

}  // namespace

AtomicOutputFile::AtomicOutputFile(std::string path) : path_(std::move(path)) {
  const std::filesystem::path final_path(path_);
  // Built by appending: GCC 12 gives a false -Wrestrict for `"." + std::string` at -O3.
  std::string name = ".";
  name += final_path.filename().string();
  name += ".tmp-";
  name += std::to_string(getpid());
  temporary_path_ = (final_path.parent_path() / name).string();
  file_ = std::fopen(temporary_path_.c_str(), "wb");
  if (file_ == nullptr) {
    throw std::runtime_error(path_ + ": cannot create: " + ErrnoMessage());
  }
}

AtomicOutputFile::~AtomicOutputFile() {
  if (committed_) return;
  if (file_ != nullptr) std::fclose(file_);
  std::remove(temporary_path_.c_str());
}

void AtomicOutputFile::Write(const std::string& text) {
  std::fwrite(text.data(), 1, text.size(), file_);
}

void AtomicOutputFile::Commit() {
  // ferror catches earlier failed writes; fclose's result catches a failed final flush.
  const bool write_failed = std::ferror(file_) != 0;
  const int close_result = std::fclose(file_);
  file_ = nullptr;
  if (write_failed || close_result != 0) {
    const std::string reason = ErrnoMessage();
    std::remove(temporary_path_.c_str());
    throw std::runtime_error(path_ + ": write failed: " + reason);
  }
  if (std::rename(temporary_path_.c_str(), path_.c_str()) != 0) {
    const std::string reason = ErrnoMessage();
    std::remove(temporary_path_.c_str());
    throw std::runtime_error(path_ + ": cannot rename into place: " + reason);
  }
  committed_ = true;
}

}  // namespace bps::cli
