// MPI Cartesian domain decomposition of the global grid into blocks, halo
// exchange of ghost layers (periodic or not per axis) and global reductions.
//
// Every rank owns one block; Decomposition::local_grid() gives its Grid
// (same h and origin, its own n and offset). Halo exchange fills the ghost
// layers of cell fields and of face fields from the neighbouring blocks (or
// from the block itself across a periodic axis with one rank on it); ghost
// layers on a non-periodic outer boundary are left untouched, boundary
// conditions own them. Packing runs as Kokkos kernels on the default
// execution space; MPI sees host mirrors of the pack buffers (no copy on
// host backends).
#pragma once

#include <mpi.h>

#include "core/fields.hpp"

namespace drum {

class Decomposition {
 public:
  // Splits `global` over the ranks of `parent` (MPI_Dims_create unless
  // `dims` is given; in 2D the z axis is never split). The communicator is
  // duplicated, so several decompositions can live side by side (sweeps run
  // cases on sub-communicators).
  Decomposition(MPI_Comm parent, const Grid& global, Int3 periodic = {{0, 0, 0}}, Int3 dims = {{0, 0, 0}});
  ~Decomposition();
  Decomposition(const Decomposition&) = delete;
  Decomposition& operator=(const Decomposition&) = delete;

  MPI_Comm comm() const { return comm_; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  Int3 dims() const { return dims_; }
  Int3 coords() const { return coords_; }
  Int3 periodic() const { return periodic_; }
  // Rank of the neighbour on side s (0 lower, 1 upper) of axis a, or
  // MPI_PROC_NULL on a non-periodic outer boundary.
  int neighbour(int a, int s) const { return neighbour_[a][s]; }
  // True if side s of axis a of this block is on the outer boundary of the
  // global box (whatever the periodicity).
  bool on_outer_boundary(int a, int s) const;

  const Grid& global_grid() const { return global_; }
  const Grid& local_grid() const { return local_; }

  // Fill ghost layers of a cell-centred field (centring = -1) or of a face
  // field of family f (centring = f).
  void exchange(ScalarField field, int centring = -1) const;
  void exchange(FaceField& u) const;

  // Global reductions over the communicator.
  Real sum(Real v) const;
  Real max(Real v) const;
  Real min(Real v) const;
  long sum(long v) const;
  void sum(Real* v, int count) const;  // in place, element-wise

 private:
  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1;
  Int3 dims_{{1, 1, 1}}, coords_{{0, 0, 0}}, periodic_{{0, 0, 0}};
  int neighbour_[3][2];
  Grid global_, local_;
};

}  // namespace drum
