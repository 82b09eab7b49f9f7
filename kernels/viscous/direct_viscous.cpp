// Banded LU of the coarsest viscous level and its substitutions
// (direct_viscous.hpp).
#include "kernels/viscous/direct_viscous.hpp"

#include "core/par_for.hpp"
#include "kernels/viscous/viscous_ops.hpp"

namespace drum::viscous {

BandLU allocate_band(long n, int kl, int ku) {
  BandLU lu;
  lu.n = n;
  lu.kl = kl;
  lu.ku = ku;
  lu.ab = View1<Real>("viscous::band_lu", long(lu.ld()) * n);
  lu.piv = View1<int>("viscous::band_piv", n);
  lu.info = View1<int>("viscous::band_info", 1);
  return lu;
}

void pack_rows(int dim, const ViscousStencil& st, const View1<long>& faces, int count, const View1<Real>& out) {
  const int ns = stencil_slots(dim);
  const View4<Real> s0 = st.s[0], s1 = st.s[1], s2 = st.s[2];
  par_for("viscous::direct_pack_rows", range_1d(count), KOKKOS_LAMBDA(const int q, const int, const int) {
    int f, i, j, k;
    unpack_fface(faces(q), f, i, j, k);
    const View4<Real>& s = f == 0 ? s0 : f == 1 ? s1 : s2;
    for (int n = 0; n < ns; ++n) out(long(q) * ns + n) = s(i, j, k, n);
  });
}

void fill_band(const View1<Real>& rows, const View1<int>& row_id, const View1<int>& cols, long nrows, int ns,
               const BandLU& lu) {
  Kokkos::deep_copy(lu.ab, Real(0));
  const View1<Real> ab = lu.ab;
  const long ld = lu.ld(), kv = lu.kl + lu.ku;
  par_for("viscous::direct_fill_band", range_1d(nrows), KOKKOS_LAMBDA(const int p, const int, const int) {
    const long r = row_id(p);
    for (int n = 0; n < ns; ++n) {
      const long c = cols(long(p) * ns + n);
      if (c >= 0) ab(kv + r - c + ld * c) = rows(long(p) * ns + n);
    }
  });
}

// dgbtf2 (LAPACK, unblocked): column j's pivot is the largest |A(r, j)|,
// j <= r <= j + kl (the first of equals); the swap spans the columns the
// rows reach so far (ju), the multipliers stay in column j below the
// diagonal (not swapped by later steps: solve_band replays the swaps in
// order).
void factor_band(const BandLU& lu) {
  const View1<Real> ab = lu.ab;
  const View1<int> piv = lu.piv, info = lu.info;
  const long n = lu.n, ld = lu.ld(), kl = lu.kl, ku = lu.ku, kv = kl + ku;
  par_for("viscous::direct_factor", range_1d(1), KOKKOS_LAMBDA(const int, const int, const int) {
    Real* const a = ab.data();
    auto A = [=](long r, long c) -> Real& { return a[kv + r - c + ld * c]; };
    info(0) = 0;
    long ju = 0;
    for (long j = 0; j < n; ++j) {
      const long km = kl < n - 1 - j ? kl : n - 1 - j;
      long p = j;
      Real big = kmath::fabs(A(j, j));
      for (long r = j + 1; r <= j + km; ++r) {
        const Real v = kmath::fabs(A(r, j));
        if (v > big) { big = v; p = r; }
      }
      piv(j) = int(p);
      if (!(big > 0)) {
        if (info(0) == 0) info(0) = int(j + 1);
        continue;
      }
      const long jr = j + ku + (p - j);
      ju = ju > jr ? ju : (jr < n - 1 ? jr : n - 1);
      if (p != j)
        for (long c = j; c <= ju; ++c) {
          const Real t = A(j, c);
          A(j, c) = A(p, c);
          A(p, c) = t;
        }
      const Real inv = Real(1) / A(j, j);
      for (long r = j + 1; r <= j + km; ++r) A(r, j) *= inv;
      for (long c = j + 1; c <= ju; ++c) {
        const Real t = A(j, c);
        if (t == Real(0)) continue;
        for (long r = j + 1; r <= j + km; ++r) A(r, c) -= A(r, j) * t;
      }
    }
  });
}

void pack_faces(const FaceField& b, const View1<long>& faces, int count, const View1<Real>& out) {
  const FaceAccess x = face_access(b);
  par_for("viscous::direct_pack", range_1d(count), KOKKOS_LAMBDA(const int q, const int, const int) {
    int f, i, j, k;
    unpack_fface(faces(q), f, i, j, k);
    out(q) = x.comp[f](i, j, k);
  });
}

// dgbtrs (no transpose): L with the swaps of every step in order, then U
// (band kv) from the bottom.
void solve_band(const BandLU& lu, const View1<Real>& packed, const View1<int>& row_id, const View1<Real>& w) {
  const View1<Real> ab = lu.ab;
  const View1<int> piv = lu.piv;
  const long n = lu.n, ld = lu.ld(), kl = lu.kl, kv = lu.kl + lu.ku;
  par_for("viscous::direct_solve", range_1d(1), KOKKOS_LAMBDA(const int, const int, const int) {
    const Real* const a = ab.data();
    auto A = [=](long r, long c) { return a[kv + r - c + ld * c]; };
    Real* const b = w.data();
    for (long p = 0; p < n; ++p) b[row_id(p)] = packed(p);
    for (long j = 0; j + 1 < n; ++j) {
      const long km = kl < n - 1 - j ? kl : n - 1 - j;
      const long p = piv(j);
      if (p != j) {
        const Real t = b[j];
        b[j] = b[p];
        b[p] = t;
      }
      const Real bj = b[j];
      for (long r = j + 1; r <= j + km; ++r) b[r] -= A(r, j) * bj;
    }
    for (long j = n - 1; j >= 0; --j) {
      b[j] /= A(j, j);
      const Real bj = b[j];
      const long r0 = j - kv > 0 ? j - kv : 0;
      for (long r = r0; r < j; ++r) b[r] -= A(r, j) * bj;
    }
  });
}

void unpack_faces(const View1<Real>& w, const View1<long>& faces, const View1<int>& ids, int count,
                  const FaceField& x) {
  const FaceAccess xa = face_access(x);
  par_for("viscous::direct_unpack", range_1d(count), KOKKOS_LAMBDA(const int q, const int, const int) {
    int f, i, j, k;
    unpack_fface(faces(q), f, i, j, k);
    xa.comp[f](i, j, k) = w(ids(q));
  });
}

}  // namespace drum::viscous
