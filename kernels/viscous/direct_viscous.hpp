// Launches of the exact coarsest-level solve of the viscous V-cycle
// (core/viscous/coarse_direct.hpp holds the numbering and the MPI): a
// banded LU with partial pivoting of the whole level's system, the same on
// every rank (LAPACK's dgbtf2 / dgbtrs, unblocked: the level has a few
// hundred unknowns, so the factor and the substitutions run as one-thread
// kernels on the default execution space; their order of operations does
// not depend on the rank count, hence neither do the bits).
//
// Band storage (LAPACK's): A(r, c) at ab[kv + r - c + ld c], kv = kl + ku,
// ld = 2 kl + ku + 1; the first kl rows of the storage take the fill-in of
// the row interchanges (U's band grows to kv).
//
// Faces are named by one long: storage indices (i, j, k) and the family f,
// i + (j << 20) + (k << 40) + (f << 60) (coarse levels: far below 2^20).
#pragma once

#include "core/fields.hpp"
#include "kernels/viscous/viscous_stencil.hpp"

namespace drum::viscous {

KOKKOS_FORCEINLINE_FUNCTION long pack_fface(int f, int i, int j, int k) {
  return long(i) | (long(j) << 20) | (long(k) << 40) | (long(f) << 60);
}
KOKKOS_FORCEINLINE_FUNCTION void unpack_fface(long p, int& f, int& i, int& j, int& k) {
  i = int(p & 0xfffff);
  j = int((p >> 20) & 0xfffff);
  k = int((p >> 40) & 0xfffff);
  f = int(p >> 60);
}

struct BandLU {
  View1<Real> ab;  // ld * n
  View1<int> piv;  // n: the row swapped with row j at step j
  View1<int> info;  // 1: 0 = regular, else 1 + the first column with a zero pivot
  long n = 0;
  int kl = 0, ku = 0;
  int ld() const { return 2 * kl + ku + 1; }
};

BandLU allocate_band(long n, int kl, int ku);

// out[q ns + s] = slot s of the row of listed face q (q < count).
void pack_rows(int dim, const ViscousStencil& st, const View1<long>& faces, int count, const View1<Real>& out);
// A = 0, then A(row_id[p], cols[p ns + s]) = rows[p ns + s] for every p <
// nrows and slot s with cols >= 0 (each (row, column) pair once).
void fill_band(const View1<Real>& rows, const View1<int>& row_id, const View1<int>& cols, long nrows, int ns,
               const BandLU& lu);
// In place; lu.info on the device tells a zero pivot (read by the caller).
void factor_band(const BandLU& lu);

// out[q] = b at listed face q (q < count).
void pack_faces(const FaceField& b, const View1<long>& faces, int count, const View1<Real>& out);
// w[row_id[p]] = packed[p] (p < n), then w = A^-1 w.
void solve_band(const BandLU& lu, const View1<Real>& packed, const View1<int>& row_id, const View1<Real>& w);
// x at listed face q = w[ids[q]] (q < count).
void unpack_faces(const View1<Real>& w, const View1<long>& faces, const View1<int>& ids, int count,
                  const FaceField& x);

}  // namespace drum::viscous
