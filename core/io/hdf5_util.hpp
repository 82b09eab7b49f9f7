// Thin RAII and error plumbing over the HDF5 C API for the parallel writers.
//
// Every rank calls every collective HDF5 function even after a local
// failure (a failed call returns at once on an invalid id), so no rank is
// left waiting in a collective; failures are collected in a Status and
// agreed on by all ranks at the end (Status::raise), which throws the same
// one-line IoError everywhere. The HDF5 error printer is silenced (Quiet)
// so a corrupt file produces our message only. Datasets are stored in C
// order with z slowest: a Grid box (x, y, z) becomes the hyperslab
// (z, y, x[, component]).
#pragma once

#include <hdf5.h>
#include <mpi.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/grid.hpp"

namespace drum::io::h5 {

// Owns one HDF5 id and closes it with the matching H5?close.
class Id {
 public:
  Id() = default;
  Id(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Id() { reset(); }
  Id(Id&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Id& operator=(Id&& o) noexcept;
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  // Closes now; returns false if the close itself failed (data not written).
  bool reset();

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

// Silences HDF5's automatic error printing for its lifetime.
class Quiet {
 public:
  Quiet();
  ~Quiet();
  Quiet(const Quiet&) = delete;
  Quiet& operator=(const Quiet&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

// First local failure; raise() agrees over the communicator.
class Status {
 public:
  // Records `what` if !cond and nothing failed before; returns cond.
  bool check(bool cond, const std::string& what);
  bool ok() const { return ok_; }
  // Collective: if any rank failed, every rank throws IoError with the
  // message of the lowest failing rank.
  void raise(MPI_Comm comm) const;

 private:
  bool ok_ = true;
  std::string msg_;
};

// Collective create (truncating) / read-only open with the MPI-IO driver;
// userblock > 0 reserves that many leading bytes (a power of 2 >= 512) that
// HDF5 skips (core/io/file_seal.hpp writes its header there).
Id create_file(const std::string& path, MPI_Comm comm, hsize_t userblock = 0);
Id open_file(const std::string& path, MPI_Comm comm);

// A hyperslab of a dataset of rank 3 (z, y, x) or 4 (z, y, x, comp).
struct Box {
  int rank = 3;
  hsize_t global[4] = {1, 1, 1, 1};
  hsize_t start[4] = {0, 0, 0, 0};
  hsize_t count[4] = {1, 1, 1, 1};
  size_t elements() const;
};
// Box of `count` cells/faces starting at global index `start` in a dataset
// of global extent `extent` (all given x, y, z); ncomp > 1 adds a 4th axis.
Box make_box(Int3 extent, Int3 start, Int3 count, int ncomp = 1);

// Collective dataset create + write of doubles (collective transfer).
bool write_doubles(hid_t file, const std::string& name, const Box& box, const double* data);
// Collective read; false (and *err set) if the dataset is missing or its
// shape differs from box.global.
bool read_doubles(hid_t file, const std::string& name, const Box& box, double* data, std::string* err);

// Whole-string datasets of bytes (no attribute size limit): rank 0's text
// is written; every rank reads all of it.
bool write_text(hid_t file, const std::string& name, const std::string& text, MPI_Comm comm);
bool read_text(hid_t file, const std::string& name, std::string& text);

// Attributes on a file or dataset (collective when writing: same values on
// every rank).
bool write_attr(hid_t obj, const std::string& name, double v);
bool write_attr(hid_t obj, const std::string& name, const std::vector<long long>& v);
bool write_attr(hid_t obj, const std::string& name, std::uint64_t v);
bool write_attr(hid_t obj, const std::string& name, const std::string& v);
bool read_attr(hid_t obj, const std::string& name, double& v);
bool read_attr(hid_t obj, const std::string& name, std::vector<long long>& v);
bool read_attr(hid_t obj, const std::string& name, std::uint64_t& v);
bool read_attr(hid_t obj, const std::string& name, std::string& v);
bool has_attr(hid_t obj, const std::string& name);

// Broadcast of a string from rank 0 (so collective writes see one value).
std::string broadcast(const std::string& s, MPI_Comm comm);

}  // namespace drum::io::h5
