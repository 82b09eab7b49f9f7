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
//
// Blocks: along axis a the N global cells are split over dims[a] blocks as
// evenly as possible, the first N % dims[a] blocks getting one more cell.
// Halo order: x, then y, then z; the exchange of axis a spans the whole
// storage (ghosts included) of the axes already exchanged and the owned
// range of the others, so edge and corner ghosts come out right. A face
// field of family f owns the faces [ng, ng + n] along f (the shared block
// face is computed by both neighbours) and exchanges only the ghost faces
// strictly outside them, matched by global face index.
// Outside a non-periodic outer side of axis a, this block's ghosts along a
// are never written; a corner ghost that is outside along a but lies in a
// neighbour's ghost region along a later axis b > a receives that
// neighbour's value there (its boundary-condition ghost), as one rank would
// hold it.
#pragma once

#include <mpi.h>

#include <cstdint>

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
  // The same on a block grid of this decomposition other than local_grid()
  // (e.g. a coarsened multigrid level: same blocks and neighbours, its own
  // n, offset and ng). Needs block.n >= block.ng along every exchanged axis.
  void exchange(ScalarField field, const Grid& block, int centring) const;

  // The block grid of any rank of comm() (for gather/scatter and I/O).
  Grid block_grid(int rank) const;
  // Cells and first global index of block `coord` of `parts` along an axis
  // of `n_global` cells (first blocks get the +1).
  static int block_cells(int n_global, int parts, int coord);
  static int block_offset(int n_global, int parts, int coord);

  // Global reductions over the communicator.
  Real sum(Real v) const;
  Real max(Real v) const;
  Real min(Real v) const;
  long sum(long v) const;
  long max(long v) const;
  long min(long v) const;
  void sum(Real* v, int count) const;  // in place, element-wise
  void sum(long* v, int count) const;  // in place, element-wise
  void max(Real* v, int count) const;  // in place, element-wise
  // In place, element-wise, MPI_INT64_T: the exact words of repro::sums
  // (core/repro_sum.hpp), whose order of addition does not matter.
  void sum_exact(std::int64_t* v, int count) const;

 private:
  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1;
  Int3 dims_{{1, 1, 1}}, coords_{{0, 0, 0}}, periodic_{{0, 0, 0}};
  int neighbour_[3][2];
  Grid global_, local_;

  // Pack buffers reused across calls (grown on demand, never shrunk), so a
  // time step allocates nothing: send to lower/upper, receive from
  // lower/upper, and their host mirrors for MPI.
  mutable View1<Real> buf_[4];
  mutable View1<Real>::HostMirror buf_h_[4];
  void reserve_buffers(long count) const;
  void exchange_axis(const ScalarField& field, const Grid& block, int centring, int a) const;
};

}  // namespace drum
