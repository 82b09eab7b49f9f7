// PLIC in the open part of a cut cell, pointwise (docs/vof.md "Cut cells").
//
// The open region of a cut cell is the cell clipped by the wall chord through
// the face crossings the apertures give: the convex polygon P whose vertices
// are the ends of the open parts of the four faces (circle_geometry.hpp
// segment_ends, the same numbers as the apertures), in cell-local units
// xi in [0,1]^2; in 3D the drum wall is a cylinder along z, so the region is
// P extruded over the cell's z extent (a prism). The granular part is
// { m . xi <= a } inside it:
//   2D  A(a) = |P ∩ {m0 x + m1 y <= a}|            (clip + shoelace, exact)
//   3D  V(a) = ∫_z0^z1 A(a - m2 z) dz               (A is piecewise quadratic
//        in its argument: Simpson between the breakpoints where a - m2 z hits
//        a vertex projection is exact)
// and the plane constant solves V(a) = alpha |P|: V is piecewise quadratic
// (2D) / cubic (3D) between the vertex projections, so bisect over those and
// solve the one bracketing piece (closed form in 2D, Illinois in 3D).
// Fixed-size arrays only: device code.
#pragma once

#include "core/geometry/drum_metric.hpp"
#include "kernels/vof/plic_point.hpp"

namespace drum::vof {

constexpr int kPolyMax = 12;  // 8 face-interval ends + one vertex per clip

struct Poly {
  int n;
  Real x[kPolyMax], y[kPolyMax];
};

KOKKOS_INLINE_FUNCTION void poly_push(Poly& P, Real x, Real y) {
  if (P.n > 0 && kmath::fabs(x - P.x[P.n - 1]) + kmath::fabs(y - P.y[P.n - 1]) <= Real(1e-15)) return;
  if (P.n < kPolyMax) {
    P.x[P.n] = x;
    P.y[P.n] = y;
    ++P.n;
  }
}

KOKKOS_INLINE_FUNCTION void poly_close(Poly& P) {
  while (P.n > 1 && kmath::fabs(P.x[0] - P.x[P.n - 1]) + kmath::fabs(P.y[0] - P.y[P.n - 1]) <= Real(1e-15)) --P.n;
}

KOKKOS_INLINE_FUNCTION void unit_square(Poly& P) {
  P.n = 4;
  P.x[0] = 0; P.y[0] = 0;
  P.x[1] = 1; P.y[1] = 0;
  P.x[2] = 1; P.y[2] = 1;
  P.x[3] = 0; P.y[3] = 1;
}

KOKKOS_INLINE_FUNCTION Real poly_area(const Poly& P) {
  Real s = 0;
  for (int k = 0; k < P.n; ++k) {
    const int l = k + 1 == P.n ? 0 : k + 1;
    s += P.x[k] * P.y[l] - P.x[l] * P.y[k];
  }
  return Real(0.5) * s;
}

// Open polygon of column (gi, gj) (global indices), counter-clockwise from
// the lower left; an interval end on a cell corner is mapped to 0 or 1
// exactly so that full faces give exact unit edges.
KOKKOS_INLINE_FUNCTION void open_polygon(const geom::DrumMetric& dm, int gi, int gj, Poly& P) {
  const Real X0 = dm.X(gi), X1 = dm.X(gi + 1), Y0 = dm.Y(gj), Y1 = dm.Y(gj + 1), R = dm.R;
  auto lx = [&](Real x) { return x <= X0 ? Real(0) : (x >= X1 ? Real(1) : x - X0); };
  auto ly = [&](Real y) { return y <= Y0 ? Real(0) : (y >= Y1 ? Real(1) : y - Y0); };
  P.n = 0;
  Real lo, hi;
  if (geom::segment_ends(R, Y0, X0, X1, lo, hi)) { poly_push(P, lx(lo), 0); poly_push(P, lx(hi), 0); }
  if (geom::segment_ends(R, X1, Y0, Y1, lo, hi)) { poly_push(P, 1, ly(lo)); poly_push(P, 1, ly(hi)); }
  if (geom::segment_ends(R, Y1, X0, X1, lo, hi)) { poly_push(P, lx(hi), 1); poly_push(P, lx(lo), 1); }
  if (geom::segment_ends(R, X0, Y0, Y1, lo, hi)) { poly_push(P, 0, ly(hi)); poly_push(P, 0, ly(lo)); }
  poly_close(P);
}

// Q = P ∩ {nx x + ny y <= d} (Sutherland-Hodgman for one convex polygon).
KOKKOS_INLINE_FUNCTION void poly_clip(const Poly& P, Real nx, Real ny, Real d, Poly& Q) {
  Q.n = 0;
  for (int k = 0; k < P.n; ++k) {
    const int l = k + 1 == P.n ? 0 : k + 1;
    const Real fk = nx * P.x[k] + ny * P.y[k] - d, fl = nx * P.x[l] + ny * P.y[l] - d;
    if (fk <= 0) poly_push(Q, P.x[k], P.y[k]);
    if ((fk < 0 && fl > 0) || (fk > 0 && fl < 0)) {
      const Real t = fk / (fk - fl);
      poly_push(Q, P.x[k] + t * (P.x[l] - P.x[k]), P.y[k] + t * (P.y[l] - P.y[k]));
    }
  }
  poly_close(Q);
}

KOKKOS_INLINE_FUNCTION Real area_below(const Poly& P, Real m0, Real m1, Real a) {
  Poly Q;
  poly_clip(P, m0, m1, a, Q);
  return Q.n >= 3 ? poly_area(Q) : Real(0);
}

// ∫_z0^z1 A(a - m2 z) dz over the prism P x [z0, z1].
KOKKOS_INLINE_FUNCTION Real prism_volume(const Poly& P, Real m0, Real m1, Real m2, Real a, Real z0, Real z1) {
  if (!(z1 > z0) || P.n < 3) return 0;
  if (m2 == 0) return area_below(P, m0, m1, a) * (z1 - z0);
  Real zb[kPolyMax + 2];
  int nb = 0;
  zb[nb++] = z0;
  for (int k = 0; k < P.n; ++k) {
    const Real z = (a - m0 * P.x[k] - m1 * P.y[k]) / m2;
    if (z > z0 && z < z1) zb[nb++] = z;
  }
  zb[nb++] = z1;
  for (int k = 1; k < nb; ++k)  // insertion sort, at most 14 entries
    for (int l = k; l > 0 && zb[l - 1] > zb[l]; --l) { const Real t = zb[l]; zb[l] = zb[l - 1]; zb[l - 1] = t; }
  Real v = 0, fa = area_below(P, m0, m1, a - m2 * zb[0]);
  for (int k = 0; k + 1 < nb; ++k) {
    const Real w = zb[k + 1] - zb[k];
    const Real fb = area_below(P, m0, m1, a - m2 * zb[k + 1]);
    if (w > 0) v += w / 6 * (fa + 4 * area_below(P, m0, m1, a - m2 * Real(0.5) * (zb[k] + zb[k + 1])) + fb);
    fa = fb;
  }
  return v;
}

// Granular volume of the cell's open region for the plane (m, a): area in 2D,
// the prism over z in [0, 1] in 3D.
template <int D>
KOKKOS_INLINE_FUNCTION Real poly_volume(const Poly& P, const Real m[3], Real a) {
  return D == 2 ? area_below(P, m[0], m[1], a) : prism_volume(P, m[0], m[1], m[2], a, 0, 1);
}

// Lowest and highest plane constant touching the region shifted by `off`.
template <int D>
KOKKOS_INLINE_FUNCTION void poly_span(const Poly& P, const Real m[3], const Real off[3], Real& lo, Real& hi) {
  const Real sh = m[0] * off[0] + m[1] * off[1] + (D == 3 ? m[2] * off[2] : Real(0));
  const Real zl = D == 3 ? kmath::min(m[2], Real(0)) : Real(0), zh = D == 3 ? kmath::max(m[2], Real(0)) : Real(0);
  for (int k = 0; k < P.n; ++k) {
    const Real p = m[0] * P.x[k] + m[1] * P.y[k] + sh;
    lo = kmath::min(lo, p + zl);
    hi = kmath::max(hi, p + zh);
  }
}

// Root of the monotone f(a) = target in [lo, hi] with f(lo) - target = flo
// < 0 < fhi = f(hi) - target: Illinois (regula falsi with halving of the
// stale end), which keeps the bracket and converges superlinearly on every
// polynomial piece.
template <class F>
KOKKOS_INLINE_FUNCTION Real illinois(const F& f, Real target, Real lo, Real hi, Real flo, Real fhi, Real scale) {
  int side = 0;
  Real x = Real(0.5) * (lo + hi);
  const Real tol = Real(4e-16) * scale;
  for (int it = 0; it < 100; ++it) {
    x = (fhi - flo) > 0 ? lo - flo * (hi - lo) / (fhi - flo) : Real(0.5) * (lo + hi);
    if (!(x > lo && x < hi)) x = Real(0.5) * (lo + hi);
    const Real fx = f(x) - target;
    if (kmath::fabs(fx) <= tol || hi - lo <= Real(4e-16) * (kmath::fabs(lo) + kmath::fabs(hi) + 1)) break;
    if (fx < 0) {
      lo = x; flo = fx;
      if (side == -1) fhi *= Real(0.5);
      side = -1;
    } else {
      hi = x; fhi = fx;
      if (side == 1) flo *= Real(0.5);
      side = 1;
    }
  }
  return x;
}

template <class F>
KOKKOS_INLINE_FUNCTION Real solve_monotone(const F& f, Real target, Real lo, Real hi, Real scale) {
  const Real flo = f(lo) - target, fhi = f(hi) - target;
  if (!(flo < 0)) return lo;
  if (!(fhi > 0)) return hi;
  return illinois(f, target, lo, hi, flo, fhi, scale);
}

// Root t in [0, 1] of the quadratic through (0, f0 < 0), (1/2, fm), (1, f1 >= 0),
// monotone there (one root in [0, 1]); the cancellation-free pair of roots.
KOKKOS_INLINE_FUNCTION Real quadratic_root01(Real f0, Real fm, Real f1) {
  const Real A = 2 * f0 - 4 * fm + 2 * f1, B = -3 * f0 + 4 * fm - f1, C = f0;
  if (kmath::fabs(A) <= Real(1e-14) * (kmath::fabs(B) + kmath::fabs(C))) return B != 0 ? -C / B : Real(0.5);
  const Real sq = kmath::sqrt(kmath::max(B * B - 4 * A * C, Real(0)));
  const Real qq = Real(-0.5) * (B + (B >= 0 ? sq : -sq));
  if (qq == 0) return Real(0.5);
  const Real r1 = qq / A, r2 = C / qq;
  auto dist = [](Real r) { return r < 0 ? -r : (r > 1 ? r - 1 : Real(0)); };
  return kmath::clamp(dist(r1) <= dist(r2) ? r1 : r2, Real(0), Real(1));
}

constexpr int kBreakMax = 96;

// Vertex projections of a region shifted by `off` onto m: the plane constants
// where its volume changes polynomial piece (3D: also + m2, the prism's top).
template <int D>
KOKKOS_INLINE_FUNCTION void poly_breaks(const Poly& P, const Real m[3], const Real off[3], Real* bp, int& n) {
  const Real sh = m[0] * off[0] + m[1] * off[1] + (D == 3 ? m[2] * off[2] : Real(0));
  for (int k = 0; k < P.n && n + 2 <= kBreakMax; ++k) {
    const Real p = m[0] * P.x[k] + m[1] * P.y[k] + sh;
    bp[n++] = p;
    if (D == 3) bp[n++] = p + m[2];
  }
}

// Root of the monotone f(a) = target, 0 < target < full, f piecewise of
// degree D in a with its pieces joined at bp[0..n) (f = 0 at the lowest,
// full at the highest): sort, bisect over the breakpoints, then on the
// bracketing piece the closed-form root of the quadratic through its ends and
// midpoint (2D: exact), Illinois on the cubic piece (3D).
template <int D, class F>
KOKKOS_INLINE_FUNCTION Real solve_piecewise(const F& f, Real target, Real full, Real* bp, int n) {
  for (int k = 1; k < n; ++k)
    for (int l = k; l > 0 && bp[l - 1] > bp[l]; --l) { const Real t = bp[l]; bp[l] = bp[l - 1]; bp[l - 1] = t; }
  if (!(target > 0)) return bp[0];
  if (!(target < full)) return bp[n - 1];
  int l = 0, h = n - 1;
  Real fl = -target, fh = full - target;
  while (h - l > 1) {
    const int c = (l + h) / 2;
    const Real fc = f(bp[c]) - target;
    if (fc < 0) { l = c; fl = fc; }
    else { h = c; fh = fc; }
  }
  const Real x0 = bp[l], x1 = bp[h];
  if (!(x1 > x0)) return x0;
  if (D == 3) return fh > 0 ? illinois(f, target, x0, x1, fl, fh, full) : x1;
  const Real fm = f(Real(0.5) * (x0 + x1)) - target;
  return x0 + quadratic_root01(fl, fm, fh) * (x1 - x0);
}

// The plane constant with poly_volume<D>(P, m, a) = c |P| for one region.
template <int D>
KOKKOS_INLINE_FUNCTION Real poly_alpha(const Poly& P, const Real m[3], Real c, Real open) {
  Real bp[kBreakMax];
  int n = 0;
  const Real off[3] = {0, 0, 0};
  poly_breaks<D>(P, m, off, bp, n);
  auto f = [&](Real a) { return poly_volume<D>(P, m, a); };
  return solve_piecewise<D>(f, c * open, open, bp, n);
}

// Granular and open volume of the donor slab of relative width s at the
// upper (or lower) side of the region along `axis` (units of the cell).
template <int D>
KOKKOS_INLINE_FUNCTION void poly_slab(const Poly& P, const Real m[3], Real a, int axis, Real s, bool upper,
                                      Real& gran, Real& open) {
  if (axis == 2) {
    const Real z0 = upper ? 1 - s : Real(0), z1 = upper ? Real(1) : s;
    gran = prism_volume(P, m[0], m[1], m[2], a, z0, z1);
    open = poly_area(P) * (z1 - z0);
    return;
  }
  // the slab as a half-plane: xi_axis >= 1 - s (upper) or xi_axis <= s
  const Real nx = axis == 0 ? (upper ? Real(-1) : Real(1)) : Real(0);
  const Real ny = axis == 1 ? (upper ? Real(-1) : Real(1)) : Real(0);
  Poly S;
  poly_clip(P, nx, ny, upper ? s - 1 : s, S);
  open = S.n >= 3 ? poly_area(S) : Real(0);
  gran = open > 0 ? poly_volume<D>(S, m, a) : Real(0);
}

}  // namespace drum::vof
