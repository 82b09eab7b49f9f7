// checkpoint.h5: the State of a run, restartable on any number of ranks.
//
// Stored globally (interior only, C order (z, y, x)): alpha, c (bi-disperse
// scenes only), p at cells; u_x, u_y (, u_z) on faces, each family with its
// own global face extent (n + 1 along its axis; a face shared by two blocks
// is written by the upper block). Attributes: format, time, step, dim,
// n_global, h, origin, ranks; the scene's canonical TOML dump as the byte
// dataset /scene_toml; caller metadata as string attributes of /metadata.
// Every dataset carries a checksum (sum over its elements of a hash of the
// global index and the bits, independent of the rank count), so bit rot is
// caught on read, and the whole file is sealed (core/io/file_seal.hpp: size
// and digest in a 512-byte HDF5 user block), so a truncated or damaged file
// is refused before HDF5 parses it. Written in parallel with collective transfers under a
// temporary name and renamed by rank 0 when all ranks have closed it.
//
// read_checkpoint restores interior cells and faces bit for bit. Ghost
// layers are not stored: the caller exchanges halos (and applies boundary
// conditions) after reading. Every failure — missing, truncated, corrupt or
// non-HDF5 file, other grid, other scene — is one IoError line on every
// rank, with HDF5's own error printing silenced.
#pragma once

#include <mpi.h>

#include <string>
#include <utility>
#include <vector>

#include "core/decomposition.hpp"
#include "core/state.hpp"

namespace drum::io {

using Metadata = std::vector<std::pair<std::string, std::string>>;

struct CheckpointInfo {
  double t = 0;
  long step = 0;
  int ranks_written = 0;  // ranks of the run that wrote it
  Metadata metadata;
};

// Collective. s is allocated for `local` (make_state); scene_text and
// metadata are taken from rank 0.
void write_checkpoint(const std::string& path, MPI_Comm comm, const Grid& local, const State& s,
                      const std::string& scene_text, const Metadata& metadata = {});
inline void write_checkpoint(const std::string& path, const Decomposition& d, const State& s,
                             const std::string& scene_text, const Metadata& metadata = {}) {
  write_checkpoint(path, d.comm(), d.local_grid(), s, scene_text, metadata);
}

// The metadata alone, without a grid or a State (collective over comm):
// what `--restart DIR` reads to rebuild the run's scene. IoError for an
// unreadable or damaged file.
Metadata read_checkpoint_metadata(const std::string& path, MPI_Comm comm);
// The value of `key` in m, or "" when absent.
std::string metadata_value(const Metadata& m, const std::string& key);

// Collective. s must be allocated for `local` (with c exactly when the
// checkpoint has c); sets s.t and s.step. Ghost layers are left untouched.
CheckpointInfo read_checkpoint(const std::string& path, MPI_Comm comm, const Grid& local, State& s,
                               const std::string& expected_scene_text);
inline CheckpointInfo read_checkpoint(const std::string& path, const Decomposition& d, State& s,
                                      const std::string& expected_scene_text) {
  return read_checkpoint(path, d.comm(), d.local_grid(), s, expected_scene_text);
}

}  // namespace drum::io
