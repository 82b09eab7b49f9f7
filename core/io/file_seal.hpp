// A seal over a whole file, checked before any parser sees its bytes.
//
// The first kSealBytes of a sealed file (an HDF5 user block, which HDF5
// and h5py skip) hold a text header: a magic line, the file's size in
// bytes and a 64-bit digest of every byte after the header. The digest is
// a sum over fixed 1 MiB chunks of a hash of (chunk index, chunk bytes),
// so ranks hash disjoint chunks in parallel and the value does not depend
// on the rank count. Any truncation, extension or changed byte is caught
// with a clear message before libhdf5 parses a damaged structure (the
// mutation fuzz of tests/fuzz showed HDF5 1.10 and Open MPI's OMPIO print
// their own errors and leave the library in a state it cannot shut down
// from on such files). Not cryptographic: it detects accidents, not forgery.
#pragma once

#include <mpi.h>

#include <cstddef>
#include <string>

namespace drum::io {

constexpr std::size_t kSealBytes = 512;  // a legal HDF5 user block size

// Collective. `path` is complete and closed, its first kSealBytes reserved
// (written as zeros); stamps the header. IoError (on every rank) on failure.
void seal_file(const std::string& path, const std::string& magic, MPI_Comm comm);

// Collective. "" when `path` carries a header with this magic whose size
// and digest match the bytes; else why not, one line, the same on every
// rank ("not a <magic> file ...", "truncated or corrupt ...", "... checksum ...").
std::string check_seal(const std::string& path, const std::string& magic, MPI_Comm comm);

}  // namespace drum::io
