// Helpers of the io tests: a temporary folder shared by all ranks, and a
// file-size limit that makes writes fail like a full disk.
#pragma once

#include <mpi.h>
#include <sys/resource.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace drum::io::test {

// Created by rank 0, name broadcast; removed (by rank 0) on destruction.
class TempDir {
 public:
  explicit TempDir(MPI_Comm comm = MPI_COMM_WORLD) : comm_(comm) {
    int rank = 0;
    MPI_Comm_rank(comm_, &rank);
    char buf[256] = "/tmp/drum_io_XXXXXX";
    if (rank == 0 && !mkdtemp(buf)) buf[0] = '\0';
    MPI_Bcast(buf, sizeof buf, MPI_CHAR, 0, comm_);
    path_ = buf;
  }
  ~TempDir() {
    MPI_Barrier(comm_);
    int rank = 0;
    MPI_Comm_rank(comm_, &rank);
    std::error_code ec;
    if (rank == 0 && !path_.empty()) std::filesystem::remove_all(path_, ec);
  }
  const std::string& path() const { return path_; }
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }

 private:
  MPI_Comm comm_;
  std::string path_;
};

// While alive, files of this process cannot grow beyond `bytes`: write(2)
// then fails with EFBIG, the closest safe stand-in for ENOSPC.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &old_);
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit r = old_;
    r.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &r);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit old_{};
  void (*old_handler_)(int) = nullptr;
};

// Number of entries of a folder whose name contains ".tmp." (left-overs).
inline int temp_files_in(const std::string& dir) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) ++n;
  return n;
}

}  // namespace drum::io::test
