// Assembled rows of the viscous operator (viscous_point.hpp), pointwise.
//
//   (A x)_f(p) = sum_n S_f(p, n) x(fam_n, p + off_n)
//
// The row of family f at face p reads 2 dim + 1 faces of its own family (p,
// p -+ e_a) and 4 faces of every other family a (p, p - e_f, p + e_a,
// p + e_a - e_f: the two cross differences d_f u_a on the edges p and
// p + e_a, and their inward fallback, which lands on the same four faces).
// Slots n (NS = 6 dim - 3: 9 in 2D, 15 in 3D):
//   0             centre (f, p)
//   1 + 2a, 2 + 2a  (f, p - e_a), (f, p + e_a)            a < dim
//   2 dim + 1 + 4m + {0, 1, 2, 3}   family a = the m-th other family:
//                 (a, p), (a, p - e_f), (a, p + e_a), (a, p + e_a - e_f)
// assemble_row derives S from the same act / wall / eta_c / eta_e reads and
// the same branches as face_diff / shear_stress / normal_stress, once per
// solve, so a sweep streams S instead of re-deriving the stencil (STYLE.md:
// assembled = the matrix-free operator to round-off; a test checks it on
// every boundary kind). Inactive rows: S = identity (slot 0 = 1).
#pragma once

#include <stdexcept>

#include "kernels/viscous/viscous_point.hpp"

namespace drum::viscous {

KOKKOS_INLINE_FUNCTION constexpr int stencil_slots(int dim) { return 6 * dim - 3; }

// Per-face assembled rows of one level (captured by value in kernels).
struct ViscousStencil {
  View4<Real> s[3];  // s[f](i, j, k, n) over the face storage of family f
};

// Weights (wp, wm) of d_a x_f between faces q and q - e_a: face_diff(c, x, f,
// a, q, th_min) = wp x(f, q) + wm x(f, q - e_a), branch by branch.
KOKKOS_FORCEINLINE_FUNCTION void face_diff_weights(const ViscousCoef& c, int f, int a, int i, int j, int k,
                                                   Real th_min, Real& wp, Real& wm) {
  int im = i, jm = j, km = k;
  shift(a, -1, im, jm, km);
  const bool ap = c.act[f](i, j, k) != 0, am = c.act[f](im, jm, km) != 0;
  wp = 0;
  wm = 0;
  if (ap && am) {
    wp = Real(1) / c.h;
    wm = -wp;
  } else if (ap) {
    const Real th = wall_theta(c.walls, f, i, j, k, 2 * a);
    if (!(th < 0)) wp = Real(1) / (kmath::max(th, th_min) * c.h);
  } else if (am) {
    const Real th = wall_theta(c.walls, f, im, jm, km, 2 * a + 1);
    if (!(th < 0)) wm = Real(-1) / (kmath::max(th, th_min) * c.h);
  }
}

// Index m of family a among the families other than f (a != f).
KOKKOS_FORCEINLINE_FUNCTION int other_index(int f, int a) { return a < f ? a : a - 1; }

// Adds sign * s_fa(q) / h of the row (f, p) to its slots; q = p + e_a
// (upper, inward = -1) or q = p (lower, inward = +1).
KOKKOS_FORCEINLINE_FUNCTION void add_shear(const ViscousCoef& c, int f, int a, int i, int j, int k, bool upper,
                                           Real* S) {
  int qi = i, qj = j, qk = k;
  if (upper) shift(a, 1, qi, qj, qk);
  const Real eta = c.eta_e[3 - f - a](qi, qj, qk);
  if (eta == Real(0)) return;
  const Real w = (upper ? Real(-1) : Real(1)) * eta / c.h;  // A = rho/dt - F: the upper edge enters F with +
  Real wp, wm;
  face_diff_weights(c, f, a, qi, qj, qk, 0, wp, wm);  // faces f at q and q - e_a
  if (upper) { S[2 + 2 * a] += w * wp; S[0] += w * wm; }
  else { S[0] += w * wp; S[1 + 2 * a] += w * wm; }
  int fi = qi, fj = qj, fk = qk;  // edge of the cross difference d_f u_a
  shift(f, -1, fi, fj, fk);
  const int q[3] = {qi, qj, qk};
  const bool fallback = c.act[a](qi, qj, qk) == 0 && c.act[a](fi, fj, fk) == 0 &&
                        !(c.plane_shear && on_box_side(c.walls, a, q[a]));
  // The cross difference uses faces a at (e, e - e_f) with e = q, or e = q +
  // inward e_a in the fallback: e = p (slots +0, +1) or p + e_a (+2, +3).
  const bool at_upper = upper != fallback;
  int ei = i, ej = j, ek = k;
  if (at_upper) shift(a, 1, ei, ej, ek);
  face_diff_weights(c, a, f, ei, ej, ek, c.cross_theta_min, wp, wm);
  const int base = 2 * c.dim + 1 + 4 * other_index(f, a) + (at_upper ? 2 : 0);
  S[base] += w * wp;
  S[base + 1] += w * wm;
}

// The assembled row of an active face (f, p) into S[0 .. NS-1] (zeroed here).
KOKKOS_INLINE_FUNCTION void assemble_row(const ViscousCoef& c, int f, int i, int j, int k, Real* S) {
  const int ns = stencil_slots(c.dim);
  for (int n = 0; n < ns; ++n) S[n] = 0;
  S[0] = c.rho_f[f](i, j, k) * c.inv_dt;
  Real wp, wm;
  {  // -[s_ff(cell p) - s_ff(cell p - e_f)] / h, s_ff(cell q) = 2 eta_c(q) d_f u_f(q + e_f)
    int ip = i, jp = j, kp = k, im = i, jm = j, km = k;
    shift(f, 1, ip, jp, kp);
    shift(f, -1, im, jm, km);
    const Real wu = Real(2) * c.eta_c(i, j, k) / c.h, wl = Real(2) * c.eta_c(im, jm, km) / c.h;
    face_diff_weights(c, f, f, ip, jp, kp, 0, wp, wm);  // faces p + e_f, p
    S[2 + 2 * f] -= wu * wp;
    S[0] -= wu * wm;
    face_diff_weights(c, f, f, i, j, k, 0, wp, wm);  // faces p, p - e_f
    S[0] += wl * wp;
    S[1 + 2 * f] += wl * wm;
  }
  for (int a = 0; a < c.dim; ++a) {
    if (a == f) continue;
    add_shear(c, f, a, i, j, k, true, S);
    add_shear(c, f, a, i, j, k, false, S);
  }
}

// (A x)_F at face (i, j, k) from the assembled row (slot order above).
template <int D, int F>
KOKKOS_FORCEINLINE_FUNCTION Real stencil_row(const View4<Real>& s, const FaceAccess& x, int i, int j, int k) {
  const ScalarField& xf = x.comp[F];
  Real y = s(i, j, k, 0) * xf(i, j, k);
  y += s(i, j, k, 1) * xf(i - 1, j, k) + s(i, j, k, 2) * xf(i + 1, j, k);
  y += s(i, j, k, 3) * xf(i, j - 1, k) + s(i, j, k, 4) * xf(i, j + 1, k);
  if (D == 3) y += s(i, j, k, 5) * xf(i, j, k - 1) + s(i, j, k, 6) * xf(i, j, k + 1);
  constexpr int fi = F == 0, fj = F == 1, fk = F == 2;
  int n = 2 * D + 1;
  for (int a = 0; a < D; ++a) {
    if (a == F) continue;
    const ScalarField& xa = x.comp[a];
    const int ai = a == 0, aj = a == 1, ak = a == 2;
    y += s(i, j, k, n) * xa(i, j, k) + s(i, j, k, n + 1) * xa(i - fi, j - fj, k - fk) +
         s(i, j, k, n + 2) * xa(i + ai, j + aj, k + ak) +
         s(i, j, k, n + 3) * xa(i + ai - fi, j + aj - fj, k + ak - fk);
    n += 4;
  }
  return y;
}

// The same row on raw pointers and linear storage indices (issue 8): the
// View accessors of stencil_row re-derive i + s1 j + s2 k (runtime
// strides, loaded from the closure) for each of the 2 NS reads, and that
// index arithmetic, not memory, was most of the colour sweep's time (perf
// annotate of SmoothK, santos 2D 80). Here the face's index is formed once
// per family and every tap is a constant offset from it. The products and
// sums are stencil_row's, in its order: the same bits.
template <int D, int F>
struct FlatRows {
  const Real* s;  // slot n of the face at storage index L: s[L + n ps]
  long ps;
  const Real* x[3];  // family a at (i, j, k): x[a][i + st[a][1] j + st[a][2] k]
  long st[3][3];     // st[a][b]: stride of family a's storage along axis b (st[a][0] = 1)

  // Checks that the rows share family F's storage layout (one index for both).
  FlatRows(const View4<Real>& sv, const FaceAccess& xa) : s(sv.data()), ps(long(sv.stride(3))) {
    for (int a = 0; a < 3; ++a) {
      const bool on = a < D;
      x[a] = on ? xa.comp[a].data() : nullptr;
      st[a][0] = 1;
      st[a][1] = on ? long(xa.comp[a].stride(1)) : 0;
      st[a][2] = on ? long(xa.comp[a].stride(2)) : 0;
    }
    if (long(sv.stride(0)) != 1 || long(sv.stride(1)) != st[F][1] || long(sv.stride(2)) != st[F][2] ||
        long(xa.comp[F].stride(0)) != 1)
      throw std::logic_error("viscous::FlatRows: stencil and face storage differ in layout");
  }
  KOKKOS_FORCEINLINE_FUNCTION long index(int a, int i, int j, int k) const { return i + st[a][1] * j + st[a][2] * k; }

  // (A x)_F at the face of storage index L (= index(F, i, j, k)).
  KOKKOS_FORCEINLINE_FUNCTION Real row(long L, int i, int j, int k) const {
    const Real* xf = x[F];
    const Real* r = s + L;
    const long sy = st[F][1], sz = st[F][2];
    Real y = r[0] * xf[L];
    y += r[ps] * xf[L - 1] + r[2 * ps] * xf[L + 1];
    y += r[3 * ps] * xf[L - sy] + r[4 * ps] * xf[L + sy];
    if (D == 3) y += r[5 * ps] * xf[L - sz] + r[6 * ps] * xf[L + sz];
    int n = 2 * D + 1;
    for (int a = 0; a < D; ++a) {
      if (a == F) continue;
      const Real* xa = x[a];
      const long La = index(a, i, j, k), sf = st[a][F], sa = st[a][a];
      y += r[n * ps] * xa[La] + r[(n + 1) * ps] * xa[La - sf] + r[(n + 2) * ps] * xa[La + sa] +
           r[(n + 3) * ps] * xa[La + sa - sf];
      n += 4;
    }
    return y;
  }
};

}  // namespace drum::viscous
