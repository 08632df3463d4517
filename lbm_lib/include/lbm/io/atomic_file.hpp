// Crash-safe file replacement: write "<path>.tmp", flush it to disk, rename it to <path>.
// A reader sees either the old file or the complete new one, never a partial file.
#ifndef LBM_IO_ATOMIC_FILE_HPP
#define LBM_IO_ATOMIC_FILE_HPP

#include <string>

namespace lbm::io {

// Throws std::runtime_error naming the path and the system's reason on any failure.
void write_file_atomically(const std::string& path, const std::string& bytes);

// Renames `from` to `to` (same file system), throwing std::runtime_error naming both.
void rename_file(const std::string& from, const std::string& to);

// Throws std::runtime_error naming `path` unless it is an existing directory.
void require_directory(const std::string& path, const std::string& what);

}  // namespace lbm::io

#endif
