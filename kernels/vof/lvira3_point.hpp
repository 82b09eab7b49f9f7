// 3D LVIRA polish of a PLIC normal, pointwise (Puckett 1991, carried to 3D):
// Gauss-Newton on the direction of m minimising
//   E(m) = sum_{s != centre} (f_s(m, a(m)) - alpha_s)^2
// over the 3x3x3 block, a(m) the plane constant of the centre cell
// (plic_point.hpp cell_alpha), f_s the fraction the plane gives neighbour s.
// For exact plane data the residuals vanish at the true normal and the
// iteration converges quadratically from a start in its basin (mixed
// Youngs-centred), so planes are exact for every orientation, also where the
// 3-cell columns are truncated (normal_point.hpp). Data no plane fits (curved
// interfaces) stop once a step gains less than 10 %.
#pragma once

#include "kernels/vof/plic_point.hpp"

namespace drum::vof {

KOKKOS_INLINE_FUNCTION Real misfit3(const Real st[27], const Real m[3], Real* res) {
  const Real a = cell_alpha<3>(m, st[13]);
  Real e = 0;
  for (int s = 0; s < 27; ++s) {
    if (s == 13) continue;
    const Real o0 = Real(s % 3 - 1), o1 = Real((s / 3) % 3 - 1), o2 = Real(s / 9 - 1);
    const Real d = cell_fraction<3>(m, a - m[0] * o0 - m[1] * o1 - m[2] * o2) - st[s];
    if (res) res[s < 13 ? s : s - 1] = d;
    e += d * d;
  }
  return e;
}

KOKKOS_INLINE_FUNCTION void unit3(Real v[3]) {
  const Real n = kmath::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (int d = 0; d < 3; ++d) v[d] /= n;
}

// Orthonormal tangent pair (e1, e2) of the unit sphere at m.
KOKKOS_INLINE_FUNCTION void tangents(const Real m[3], Real e1[3], Real e2[3]) {
  const int ax = kmath::fabs(m[0]) <= kmath::fabs(m[1]) ? (kmath::fabs(m[0]) <= kmath::fabs(m[2]) ? 0 : 2)
                                                        : (kmath::fabs(m[1]) <= kmath::fabs(m[2]) ? 1 : 2);
  e1[0] = e1[1] = e1[2] = 0;
  e1[ax] = 1;
  const Real dp = m[ax];
  for (int d = 0; d < 3; ++d) e1[d] -= dp * m[d];
  unit3(e1);
  e2[0] = m[1] * e1[2] - m[2] * e1[1];
  e2[1] = m[2] * e1[0] - m[0] * e1[2];
  e2[2] = m[0] * e1[1] - m[1] * e1[0];
}

// True where the nine 3-cell columns of st along the axis dominating m all
// run from grains (alpha = 1) to air (alpha = 0) in m's direction: the
// heights are then exact for a plane and so is the mixed Youngs-centred
// normal, which needs no polish (most cells of a resolved interface).
KOKKOS_INLINE_FUNCTION bool columns_complete(const Real st[27], const Real m[3]) {
  int ax = 0;
  for (int d = 1; d < 3; ++d)
    if (kmath::fabs(m[d]) > kmath::fabs(m[ax])) ax = d;
  const Real eps = Real(1e-12);
  for (int u = -1; u <= 1; ++u)
    for (int v = -1; v <= 1; ++v) {
      int lo[3], hi[3];
      const int b = (ax + 1) % 3, c = (ax + 2) % 3;
      lo[ax] = m[ax] > 0 ? -1 : 1;  // the grain end
      hi[ax] = -lo[ax];
      lo[b] = hi[b] = u;
      lo[c] = hi[c] = v;
      const Real g = st[(lo[0] + 1) + 3 * (lo[1] + 1) + 9 * (lo[2] + 1)];
      const Real e = st[(hi[0] + 1) + 3 * (hi[1] + 1) + 9 * (hi[2] + 1)];
      if (!(g >= 1 - eps && e <= eps)) return false;
    }
  return true;
}

// m: the start on entry (any norm, nonzero), the polished normal on exit
// (unit L2 norm). Returns the misfit.
KOKKOS_INLINE_FUNCTION Real lvira3_polish(const Real st[27], Real m[3]) {
  unit3(m);
  Real r0[26], rp[26], rn[26], J[2][26];
  Real e = misfit3(st, m, r0);
  for (int it = 0; it < 6 && e > Real(1e-28); ++it) {
    Real e1[3], e2[3];
    tangents(m, e1, e2);
    const Real h = Real(1e-7);
    for (int c = 0; c < 2; ++c) {
      const Real* t = c == 0 ? e1 : e2;
      Real mp[3] = {m[0] + h * t[0], m[1] + h * t[1], m[2] + h * t[2]};
      misfit3(st, mp, rp);
      for (int l = 0; l < 26; ++l) J[c][l] = (rp[l] - r0[l]) / h;
    }
    Real A11 = 0, A12 = 0, A22 = 0, b1 = 0, b2 = 0;
    for (int l = 0; l < 26; ++l) {
      A11 += J[0][l] * J[0][l]; A12 += J[0][l] * J[1][l]; A22 += J[1][l] * J[1][l];
      b1 -= J[0][l] * r0[l]; b2 -= J[1][l] * r0[l];
    }
    const Real det = A11 * A22 - A12 * A12;
    if (!(det > Real(1e-30) * (A11 * A22 + Real(1e-300)))) break;
    const Real du = (b1 * A22 - b2 * A12) / det, dv = (A11 * b2 - A12 * b1) / det;
    Real mn[3] = {m[0] + du * e1[0] + dv * e2[0], m[1] + du * e1[1] + dv * e2[1], m[2] + du * e1[2] + dv * e2[2]};
    unit3(mn);
    const Real en = misfit3(st, mn, rn);
    if (!(en < e)) break;
    const bool slow = en > Real(0.9) * e;
    e = en;
    for (int d = 0; d < 3; ++d) m[d] = mn[d];
    for (int l = 0; l < 26; ++l) r0[l] = rn[l];
    if (slow) break;
  }
  return e;
}

}  // namespace drum::vof
