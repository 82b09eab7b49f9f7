// Whole-file seal: header in the first kSealBytes, parallel digest of the rest
// (see file_seal.hpp).
#include "core/io/file_seal.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "core/io/atomic_file.hpp"
#include "core/io/hdf5_util.hpp"

namespace drum::io {
namespace {

constexpr std::uint64_t kChunk = std::uint64_t(1) << 20;

std::uint64_t mix(std::uint64_t x) {  // splitmix64 finaliser
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// Word-wise hash; every step is a bijection of h, so one changed word
// always changes the result.
std::uint64_t chunk_hash(const unsigned char* p, std::size_t n) {
  std::uint64_t h = 0x243f6a8885a308d3ull ^ n;
  const auto step = [&h](std::uint64_t w) {
    h ^= w * 0x87c37b91114253d5ull;
    h = ((h << 31) | (h >> 33)) * 0x4cf5ad432745937full;
  };
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, p + i, 8);
    step(w);
  }
  std::uint64_t tail = 0;
  std::memcpy(&tail, p + i, n - i);
  step(tail);
  return mix(h);
}

// Sum over this rank's chunks (chunk c belongs to rank c % ranks) of the
// bytes after the header; false and *err on a read failure.
bool local_digest(const std::string& path, std::uint64_t size, int rank, int ranks, std::uint64_t* sum,
                  std::string* err) {
  *sum = 0;
  if (size <= kSealBytes) return true;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    *err = std::strerror(errno);
    return false;
  }
  std::vector<unsigned char> buf(kChunk);
  const std::uint64_t body = size - kSealBytes, chunks = (body + kChunk - 1) / kChunk;
  bool ok = true;
  for (std::uint64_t c = std::uint64_t(rank); c < chunks && ok; c += std::uint64_t(ranks)) {
    const std::uint64_t n = c + 1 < chunks ? kChunk : body - c * kChunk;
    std::uint64_t got = 0;
    while (got < n) {
      const ssize_t r = ::pread(fd, buf.data() + got, n - got, off_t(kSealBytes + c * kChunk + got));
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0) {
        *err = r < 0 ? std::strerror(errno) : "the file shrank while being read";
        ok = false;
        break;
      }
      got += std::uint64_t(r);
    }
    if (ok) *sum += mix(c ^ chunk_hash(buf.data(), std::size_t(n)));
  }
  ::close(fd);
  return ok;
}

// Collective digest of a file of `size` bytes (size the same on all ranks).
std::uint64_t digest(const std::string& path, std::uint64_t size, MPI_Comm comm, h5::Status& st) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  std::uint64_t sum = 0;
  std::string err;
  st.check(local_digest(path, size, rank, ranks, &sum, &err), "cannot read " + path + ": " + err);
  MPI_Allreduce(MPI_IN_PLACE, &sum, 1, MPI_UINT64_T, MPI_SUM, comm);
  return sum + mix(size);
}

std::string header_text(const std::string& magic, std::uint64_t size, std::uint64_t d) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "\nbytes %" PRIu64 "\ndigest %016" PRIx64 "\n", size, d);
  std::string h = magic + buf;
  h.resize(kSealBytes, '\0');
  return h;
}

// Rank 0: the file's size and the header's claims; "" or why they cannot be read.
std::string read_header(const std::string& path, const std::string& magic, std::uint64_t v[3]) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::strerror(errno);
  struct stat sb;
  std::string block(kSealBytes, '\0');
  const bool got = ::fstat(fd, &sb) == 0 && ::pread(fd, &block[0], kSealBytes, 0) == ssize_t(kSealBytes);
  ::close(fd);
  const std::string not_ours = "not a " + magic + " (not an HDF5 file written by drum_kokkos, or truncated or corrupt)";
  if (!got || block.compare(0, magic.size() + 1, magic + "\n") != 0) return not_ours;
  v[0] = std::uint64_t(sb.st_size);
  if (std::sscanf(block.c_str() + magic.size(), "\nbytes %" SCNu64 "\ndigest %" SCNx64, &v[1], &v[2]) != 2)
    return not_ours;
  return "";
}

}  // namespace

void seal_file(const std::string& path, const std::string& magic, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  h5::Status st;
  std::uint64_t size = 0;
  if (rank == 0) {
    struct stat sb;
    st.check(::stat(path.c_str(), &sb) == 0, "cannot seal " + path + ": " + std::strerror(errno));
    size = std::uint64_t(sb.st_size);
  }
  MPI_Bcast(&size, 1, MPI_UINT64_T, 0, comm);
  st.raise(comm);
  const std::uint64_t d = digest(path, size, comm, st);
  if (rank == 0 && st.ok()) {
    const std::string h = header_text(magic, size, d);
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    const bool ok = fd >= 0 && ::pwrite(fd, h.data(), h.size(), 0) == ssize_t(h.size());
    const int err = errno;
    if (fd >= 0) ::close(fd);
    st.check(ok, "cannot seal " + path + ": " + std::strerror(err));
  }
  st.raise(comm);
}

std::string check_seal(const std::string& path, const std::string& magic, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::uint64_t v[3] = {0, 0, 0};  // actual size, header size, header digest
  std::string why = rank == 0 ? read_header(path, magic, v) : "";
  if (why.empty() && rank == 0 && v[0] != v[1])
    why = "truncated or corrupt (" + std::to_string(v[0]) + " bytes, its header says " + std::to_string(v[1]) + ")";
  why = h5::broadcast(why, comm);
  if (!why.empty()) return why;
  MPI_Bcast(v, 3, MPI_UINT64_T, 0, comm);
  h5::Status st;
  const std::uint64_t d = digest(path, v[0], comm, st);
  try {
    st.raise(comm);
  } catch (const IoError& e) {
    return e.what();
  }
  return d == v[2] ? "" : "corrupt file (the checksum over its bytes does not match its header)";
}

}  // namespace drum::io
