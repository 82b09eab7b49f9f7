// Atomic file replacement: a killed run never leaves a half-written output.
//
// Every writer of core/io produces its bytes in `<name>.tmp.<pid>` in the
// target's own folder (same file system, so rename(2) is atomic), fsyncs
// it, renames it over the target and fsyncs the folder. Readers therefore
// see either the previous complete version or the new complete version.
// Any failure (unwritable folder, ENOSPC, EFBIG, ...) removes the temporary
// file, leaves the previous version untouched and throws IoError with one
// line: what was being done, the path and strerror(errno).
#pragma once

#include <stdexcept>
#include <string>

namespace drum::io {

// The one exception type of core/io; what() is a single line naming the path.
struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// "<path>.tmp.<pid>"; pid defaults to this process (parallel writers pass
// rank 0's pid so that every rank names the same temporary file).
std::string temp_name(const std::string& path, long pid = -1);

// Writes `data` to `path` atomically (temporary file, fsync, rename).
void write_file_atomic(const std::string& path, const std::string& data);

// Renames a finished temporary file over `path` after fsyncing it, then
// fsyncs the folder so the rename itself survives a crash. Removes `tmp`
// and throws IoError on failure.
void commit_temp_file(const std::string& tmp, const std::string& path);

// Creates a folder and its parents (like mkdir -p); IoError if it cannot,
// or if the path exists and is not a writable folder.
void ensure_directory(const std::string& dir);

// "" if `dir` is a folder this process can create files in, else the
// strerror text of why not (ENOENT, ENOTDIR, EACCES, EROFS ...).
std::string folder_problem(const std::string& dir);

// "" if `bytes` more bytes fit in `dir` now, else strerror of why not
// (ENOSPC, EFBIG under a file-size limit). Allocates and frees a probe file
// with fallocate(2); file systems without fallocate are not checked. The
// HDF5 writers call it first: HDF5 1.10 cannot recover from a failed close
// (its file object stays half-destroyed and crashes MPI_Finalize), so a
// full disk must be caught before HDF5 writes anything.
std::string space_problem(const std::string& dir, unsigned long long bytes);

// Folder part of a path ("." when there is none) and the last component.
std::string dir_name(const std::string& path);
std::string base_name(const std::string& path);

// Whole file as bytes; IoError if it cannot be read.
std::string read_file(const std::string& path);

}  // namespace drum::io
