// MPI side of one multigrid level: the ranks holding it, their neighbours,
// the 1-deep halo exchange of cell fields, global sums, and the gather /
// scatter that agglomerate a level onto rank 0 when coarse grids become too
// small to stay distributed (DESIGN.md §2 Multigrid).
//
// Distributed levels (the finest and every coarse block = fine block / 2 of
// the same ranks) exchange and reduce through the Decomposition of the fine
// grid (Decomposition::exchange on a block grid). Only the agglomerated
// levels, which live on rank 0 alone (MPI_COMM_SELF, a periodic side is its
// own neighbour), and stand-alone single-block solvers use the light
// exchange here. Pack and unpack run as Kokkos kernels; MPI sees host
// mirrors of the buffers (no copy on host backends).
#pragma once

#include <mpi.h>

#include <cstdint>
#include <vector>

#include "core/decomposition.hpp"
#include "core/grid.hpp"

namespace drum::pressure {

class LevelComm {
 public:
  LevelComm() = default;
  // comm: the ranks of this level (MPI_COMM_NULL on ranks not in it);
  // nb[a][s]: neighbour ranks in comm (MPI_PROC_NULL on a box side).
  LevelComm(MPI_Comm comm, const int nb[3][2]);
  // The ranks and neighbours of d; d must outlive this object and its copies.
  explicit LevelComm(const Decomposition& d);

  bool member() const { return comm_ != MPI_COMM_NULL; }
  MPI_Comm comm() const { return comm_; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  int neighbour(int a, int s) const { return nb_[a][s]; }

  // Fills the ghost layer adjacent to the interior (one deep, corners
  // included: axes are exchanged in order over the full extent of the others).
  void exchange(const Grid& g, const ScalarField& f) const;
  Real sum(Real v) const;
  void sum(Real* v, int n) const;
  Real max(Real v) const;
  int min(int v) const;
  // The two reductions of repro::sums (core/repro_sum.hpp), in place.
  void max(Real* v, int n) const;
  void sum_exact(std::int64_t* v, int n) const;

 private:
  const Decomposition* decomp_ = nullptr;
  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1;
  int nb_[3][2] = {{MPI_PROC_NULL, MPI_PROC_NULL}, {MPI_PROC_NULL, MPI_PROC_NULL}, {MPI_PROC_NULL, MPI_PROC_NULL}};
  mutable View1<Real> send_, recv_;
};

// Gathers the interior blocks of a distributed level onto rank 0 (root
// grid = the whole level with its own ghost layer) and scatters back.
class Agglomeration {
 public:
  Agglomeration() = default;
  Agglomeration(const LevelComm& comm, const Grid& local, const Grid& root);
  // centring -1: cells; f: faces of family f (block-boundary faces of both
  // neighbours carry the same value and land on the same root face).
  void gather(const ScalarField& local_field, const ScalarField& root_field, int centring) const;
  void scatter(const ScalarField& root_field, const ScalarField& local_field) const;

 private:
  Range3 local_range(int centring) const;
  Range3 root_range(int r, int centring) const;
  LevelComm comm_;
  Grid local_, root_;
  std::vector<Int3> offsets_, sizes_;  // interior block of every rank (rank 0 only)
};

}  // namespace drum::pressure
