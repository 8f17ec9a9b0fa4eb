#include "output_directory.h"

#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "cli_error.h"

namespace bps::cli {

OutputDirectory::OutputDirectory(std::string path, const std::string& field)
    : path_(std::move(path)) {
  std::error_code error;
  if (std::filesystem::exists(path_, error)) {
    if (!std::filesystem::is_directory(path_, error)) {
      throw UsageError(field, "'" + path_ + "' exists and is not a directory");
    }
    return;
  }
  if (!std::filesystem::create_directories(path_, error) || error) {
    throw std::runtime_error(field + ": cannot create directory '" + path_ + "': " +
                             error.message());
  }
  created_ = true;
}

OutputDirectory::~OutputDirectory() {
  if (created_ && !keep_) {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);  // only succeeds when empty
  }
}

}  // namespace bps::cli
