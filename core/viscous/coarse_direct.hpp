// The exact solve of the viscous V-cycle's coarsest level
// (ViscousOptions::coarse_direct; docs/viscous.md "Session 12"): the level's
// unknown faces of ALL ranks as one global system, numbered in one global
// order (cell-major, the families of a cell adjacent: key = ((gk (Ny + 1) +
// gj) (Nx + 1) + gi) dim + f over the active faces, which keeps the band
// narrow, about dim (Nx + 1) in 2D), factored by banded LU with partial
// pivoting on every rank alike. Every rank count therefore factors the same
// matrix in the same order and gets the same bits.
//
//   factor(st)   once per solve (set_dt): the assembled rows of the owned
//                unknown faces, MPI_Allgatherv, band filled, factored.
//   solve(b, x)  every V-cycle: the owned faces of b gathered to every rank
//                (MPI_Allgatherv through host mirrors: no copy on a host
//                backend), the substitutions, and x written on every face of
//                the block's storage that is a global unknown, the ghosts
//                included: what a halo exchange would bring, without one.
// x keeps its values on the faces that are not unknowns (0 after set_zero),
// as the Gauss-Seidel sweeps leave them. Not for periodic sides (the global
// numbering would have to wrap).
#pragma once

#include <vector>

#include "core/decomposition.hpp"
#include "kernels/viscous/direct_viscous.hpp"
#include "kernels/viscous/viscous_point.hpp"

namespace drum::viscous {

class CoarseDirect {
 public:
  // Collective. g and c: the level's block and coefficients (c.act set).
  CoarseDirect(const Decomposition& dec, const Grid& g, const ViscousCoef& c);

  long unknowns() const { return lu_.n; }
  int lower() const { return lu_.kl; }
  int upper() const { return lu_.ku; }

  // Collective. st: the level's assembled rows (assemble_stencil).
  void factor(const ViscousStencil& st);
  // Collective; x = A^-1 b on the level's unknowns (after factor).
  void solve(const FaceField& b, const FaceField& x);

 private:
  const Decomposition& dec_;
  int dim_ = 2, ns_ = 9;
  int n_mine_ = 0;                      // this rank's owned unknown faces
  std::vector<int> counts_, displs_;    // every rank's owned unknowns, rank order
  View1<long> mine_;                    // their faces, pack order
  View1<int> row_of_;                   // position in the concatenation -> unknown
  View1<int> cols_;                     // position * ns + slot -> unknown or -1
  View1<long> store_;                   // the block's stored faces that are unknowns
  View1<int> store_id_;
  int n_store_ = 0;
  BandLU lu_;
  View1<Real> rows_mine_, rows_all_, vec_mine_, vec_all_, work_;
  std::vector<int> row_counts_, row_displs_;

  void allgather(const View1<Real>& mine, const View1<Real>& all, const std::vector<int>& counts,
                 const std::vector<int>& displs) const;
};

}  // namespace drum::viscous
