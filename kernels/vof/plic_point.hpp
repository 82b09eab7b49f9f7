// PLIC geometry, pointwise: exact plane-constant <-> volume relations for a
// rectangular cell (Scardovelli & Zaleski, J. Comput. Phys. 164, 2000).
//
// Cell-local coordinates xi in [0,1]^d (origin at the cell's lower corner);
// the granular region is { xi : m . xi <= a }, m pointing from grains to
// air. A box of widths w is the unit cell with m_k -> m_k w_k, so the same
// functions give the volume of any axis-aligned sub-box (the donor slabs of
// the split advection). Reduction to the canonical case: reflect axes with
// m_k < 0, scale by |m|_1, so m_k >= 0, sum m_k = 1, and use V(1-a) = 1-V(a)
// to keep a <= 1/2. In 3D with m1 <= m2 <= m3 the inclusion-exclusion sum
//   V = [a^3 - sum (a-m_k)+^3 + (a-m1-m2)+^3] / (6 m1 m2 m3)
// is rewritten piecewise with t = (a - m_k)/m1 in [0,1], so no branch divides
// by a vanishing component (planes parallel to faces or edges are exact).
// Inverses are closed form (square/cube roots; Cardano for the two cubic
// pieces), then one Newton step on the stable forward formula polishes the
// cubic roots to round-off.
#pragma once

#include "core/kokkos_compat.hpp"
#include "core/types.hpp"

namespace drum::vof {

// ---- 2D canonical: m1, m2 >= 0, m1 + m2 = 1 --------------------------------
KOKKOS_INLINE_FUNCTION Real line_area_canon(Real m1, Real m2, Real a) {
  if (a <= 0) return 0;
  if (a >= 1) return 1;
  bool flip = a > Real(0.5);
  if (flip) a = 1 - a;
  if (m1 > m2) { Real t = m1; m1 = m2; m2 = t; }
  // a <= 1/2 <= m2: the line leaves through the m2-side faces.
  Real v = a < m1 ? a * a / (2 * m1 * m2) : (a - Real(0.5) * m1) / m2;
  return flip ? 1 - v : v;
}

KOKKOS_INLINE_FUNCTION Real line_alpha_canon(Real m1, Real m2, Real c) {
  if (c <= 0) return 0;
  if (c >= 1) return 1;
  bool flip = c > Real(0.5);
  if (flip) c = 1 - c;
  if (m1 > m2) { Real t = m1; m1 = m2; m2 = t; }
  const Real c1 = Real(0.5) * m1 / m2;  // area when a = m1
  Real a = c < c1 ? kmath::sqrt(2 * m1 * m2 * c) : c * m2 + Real(0.5) * m1;
  return flip ? 1 - a : a;
}

// ---- 3D canonical: 0 <= m1 <= m2 <= m3, m1 + m2 + m3 = 1, 0 <= a <= 1/2 ----
KOKKOS_INLINE_FUNCTION Real plane_volume_half(Real m1, Real m2, Real m3, Real a) {
  if (a <= 0) return 0;
  if (a >= m1 + m2) return (2 * a - m1 - m2) / (2 * m3);  // cuts the 4 edges along axis 3
  if (a >= m3) {                                         // a < m1+m2 so m1 > 0
    const Real t2 = (a - m2) / m1, t3 = (a - m3) / m1;
    return (3 * a * a - 3 * a * m1 + m1 * m1 * (1 - t2 * t2 * t2 - t3 * t3 * t3)) / (6 * m2 * m3);
  }
  if (a >= m2) {  // m1 > a - m2 >= 0
    const Real t = (a - m2) / m1;
    return (3 * a * a - 3 * a * m1 + m1 * m1 * (1 - t * t * t)) / (6 * m2 * m3);
  }
  if (a >= m1) return (3 * a * a - 3 * a * m1 + m1 * m1) / (6 * m2 * m3);
  return a * a * a / (6 * m1 * m2 * m3);
}

// dV/da of the two cubic pieces (for the Newton polish).
KOKKOS_INLINE_FUNCTION Real plane_dvda_cubic(Real m1, Real m2, Real m3, Real a) {
  Real s = 0;
  const Real t2 = (a - m2) / m1;
  s += t2 > 0 ? t2 * t2 : 0;
  const Real t3 = (a - m3) / m1;
  s += t3 > 0 ? t3 * t3 : 0;
  return (2 * a - m1 - m1 * s) / (2 * m2 * m3);
}

// The real root of x^3 + b x^2 + c x + d = 0 closest to [lo, hi], clamped.
KOKKOS_INLINE_FUNCTION Real cubic_root_in(Real b, Real c, Real d, Real lo, Real hi) {
  const Real p = c - b * b / 3, q = 2 * b * b * b / 27 - b * c / 3 + d;
  const Real mid = Real(0.5) * (lo + hi);
  Real best = mid, dist = Real(1e300);
  auto consider = [&](Real x) {
    const Real r = x - b / 3;
    const Real e = r < lo ? lo - r : (r > hi ? r - hi : 0);
    if (e < dist) { dist = e; best = r; }
  };
  const Real disc = q * q / 4 + p * p * p / 27;
  if (disc > 0 || p >= 0) {
    const Real sq = kmath::sqrt(kmath::max(disc, Real(0)));
    consider(kmath::cbrt(-q / 2 + sq) + kmath::cbrt(-q / 2 - sq));
  } else {
    const Real r = 2 * kmath::sqrt(-p / 3);
    const Real arg = kmath::clamp(3 * q / (p * r), Real(-1), Real(1));
    const Real phi = kmath::acos(arg) / 3;
    const Real two_pi_3 = Real(2.0943951023931954923);
    for (int k = 0; k < 3; ++k) consider(r * kmath::cos(phi - k * two_pi_3));
  }
  return kmath::clamp(best, lo, hi);
}

// Inverse of plane_volume_half for 0 <= v <= 1/2.
KOKKOS_INLINE_FUNCTION Real plane_alpha_half(Real m1, Real m2, Real m3, Real v) {
  if (v <= 0) return 0;
  const Real v1 = plane_volume_half(m1, m2, m3, m1);
  if (v <= v1) return kmath::cbrt(6 * m1 * m2 * m3 * v);
  const Real v2 = plane_volume_half(m1, m2, m3, m2);
  if (v <= v2) return Real(0.5) * m1 + kmath::sqrt(kmath::max(2 * m2 * m3 * v - m1 * m1 / 12, Real(0)));
  const Real m12 = m1 + m2;
  const Real top = m3 < m12 ? m3 : m12;  // end of the first cubic piece
  const Real v3 = plane_volume_half(m1, m2, m3, top);
  Real lo, hi, a;
  if (v <= v3) {  // a^3 - (a-m1)^3 - (a-m2)^3 = 6 m1 m2 m3 v
    lo = m2; hi = top;
    a = cubic_root_in(-3 * m12, 3 * (m1 * m1 + m2 * m2), 6 * m1 * m2 * m3 * v - m1 * m1 * m1 - m2 * m2 * m2, lo, hi);
  } else if (m3 >= m12) {
    return m3 * v + Real(0.5) * m12;
  } else {  // a^3 - sum (a-m_k)^3 = 6 m1 m2 m3 v, divided by -2
    lo = m3; hi = Real(0.5);
    const Real s2 = m1 * m1 + m2 * m2 + m3 * m3, s3 = m1 * m1 * m1 + m2 * m2 * m2 + m3 * m3 * m3;
    a = cubic_root_in(Real(-1.5), Real(1.5) * s2, (6 * m1 * m2 * m3 * v - s3) / 2, lo, hi);
  }
  for (int it = 0; it < 2; ++it) {
    const Real f = plane_volume_half(m1, m2, m3, a) - v, df = plane_dvda_cubic(m1, m2, m3, a);
    if (df > 0) a = kmath::clamp(a - f / df, lo, hi);
  }
  return a;
}

KOKKOS_INLINE_FUNCTION void sort3(Real& a, Real& b, Real& c) {
  Real t;
  if (a > b) { t = a; a = b; b = t; }
  if (b > c) { t = b; b = c; c = t; }
  if (a > b) { t = a; a = b; b = t; }
}

KOKKOS_INLINE_FUNCTION Real plane_volume_canon(Real m1, Real m2, Real m3, Real a) {
  if (a <= 0) return 0;
  if (a >= 1) return 1;
  sort3(m1, m2, m3);
  return a <= Real(0.5) ? plane_volume_half(m1, m2, m3, a) : 1 - plane_volume_half(m1, m2, m3, 1 - a);
}

KOKKOS_INLINE_FUNCTION Real plane_alpha_canon(Real m1, Real m2, Real m3, Real v) {
  if (v <= 0) return 0;
  if (v >= 1) return 1;
  sort3(m1, m2, m3);
  return v <= Real(0.5) ? plane_alpha_half(m1, m2, m3, v) : 1 - plane_alpha_half(m1, m2, m3, 1 - v);
}

// ---- General normals (any sign, any scale) on the unit cell --------------
// Fraction of [0,1]^D with m . xi <= a. A zero normal means no plane: the
// cell is all grains for a >= 0.
template <int D>
KOKKOS_INLINE_FUNCTION Real cell_fraction(const Real m[3], Real a) {
  Real s = 0, shift = 0, mm[3] = {0, 0, 0};
  for (int k = 0; k < D; ++k) {
    mm[k] = kmath::fabs(m[k]);
    s += mm[k];
    if (m[k] < 0) shift += mm[k];
  }
  if (!(s > Real(1e-300))) return a >= 0 ? Real(1) : Real(0);
  const Real ac = (a + shift) / s;
  for (int k = 0; k < D; ++k) mm[k] /= s;
  if (D == 2) return line_area_canon(mm[0], mm[1], ac);
  return plane_volume_canon(mm[0], mm[1], mm[2], ac);
}

// The plane constant a with cell_fraction<D>(m, a) = c (m must be nonzero).
template <int D>
KOKKOS_INLINE_FUNCTION Real cell_alpha(const Real m[3], Real c) {
  Real s = 0, shift = 0, mm[3] = {0, 0, 0};
  for (int k = 0; k < D; ++k) {
    mm[k] = kmath::fabs(m[k]);
    s += mm[k];
    if (m[k] < 0) shift += mm[k];
  }
  for (int k = 0; k < D; ++k) mm[k] /= s;
  const Real ac = D == 2 ? line_alpha_canon(mm[0], mm[1], c) : plane_alpha_canon(mm[0], mm[1], mm[2], c);
  return ac * s - shift;
}

// Fraction of grains in the slab of relative width s (0 < s <= 1) along
// `axis` at the upper side of the cell (upper = true) or at its lower side:
// the donor region of a face flux in a split sweep.
template <int D>
KOKKOS_INLINE_FUNCTION Real slab_fraction(const Real m[3], Real a, int axis, Real s, bool upper) {
  Real ms[3] = {m[0], m[1], m[2]};
  ms[axis] = m[axis] * s;
  const Real as = upper ? a - m[axis] * (1 - s) : a;
  return cell_fraction<D>(ms, as);
}

}  // namespace drum::vof
