#pragma once
/// Durable, atomic replacement of a small file: the checkpoint of a tuning session must be
/// either the previous one or the new one after a crash, kill -9 or power loss, never a mix.

#include <string>

namespace bps::link {

/// Writes `text` to a temporary file next to `path` (".NAME.tmp-PID"), fsyncs it, renames it
/// over `path` (atomic within one directory, POSIX rename(2)) and fsyncs the directory. Throws
/// std::runtime_error naming `path` and the reason on any failure, leaving `path` as it was.
void WriteFileAtomically(const std::string& path, const std::string& text);

/// The whole file; throws std::runtime_error naming `path` when it cannot be read.
std::string ReadWholeFile(const std::string& path);

}  // namespace bps::link
