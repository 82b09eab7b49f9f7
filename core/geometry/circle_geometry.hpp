// Closed-form geometry of a disc D = {x^2 + y^2 < R^2} (centred at the origin)
// against axis-aligned rectangles and grid segments; pointwise, device-safe.
//
//   |[x0,x1] x [y0,y1] ∩ D| = ∫ |[y0,y1] ∩ [-s(x), s(x)]| dx,  s(x) = sqrt(R^2 - x^2)
//
// evaluated exactly with the chord's breakpoints (no sub-sampling). Instead of
// the textbook G(x) = (x s(x) + R^2 asin(x/R))/2, whose differences lose
// |G| ~ R^2 against a cell area h^2, each arc piece is written as trapezoid +
// circular segment, S = R^2/2 (theta - sin theta) with theta - sin theta from
// its Taylor series for small theta: every term is positive, so the result is
// as exact as its inputs (about eps R h absolute; in units of h, eps R/h).
//
// Mirror images give bitwise mirrored results: rectangles are split at the
// axes, each piece is folded into the first quadrant (where the arc is one
// monotone piece) and pieces are summed in commutative pairs; half chords are
// even in their argument bitwise. Callers pass coordinates relative to the
// centre, usually in units of h (then areas are volume fractions).
#pragma once

#include "core/kokkos_compat.hpp"
#include "core/types.hpp"

namespace drum::geom {

using Real2 = Vec<Real, 2>;

// Half chord s(t) = sqrt(R^2 - t^2), 0 for |t| >= R. (R - |t|)(R + |t|) has
// no cancellation near the wall, and |t| makes it even in t bitwise.
KOKKOS_INLINE_FUNCTION Real half_chord(Real R, Real t) {
  const Real a = kmath::fabs(t);
  if (!(a < R)) return Real(0);
  return kmath::sqrt((R - a) * (R + a));
}

// |[y0, y1] ∩ [-s, s]|.
KOKKOS_INLINE_FUNCTION Real interval_overlap(Real y0, Real y1, Real s) {
  const Real lo = kmath::max(y0, -s), hi = kmath::min(y1, s);
  return hi > lo ? hi - lo : Real(0);
}

// Length of the segment {x} x [y0, y1] inside D (the same with x, y swapped).
KOKKOS_INLINE_FUNCTION Real segment_length(Real R, Real x, Real y0, Real y1) {
  return interval_overlap(y0, y1, half_chord(R, x));
}

// End points of {x} x [y0, y1] ∩ D; false when the intersection is empty.
KOKKOS_INLINE_FUNCTION bool segment_ends(Real R, Real x, Real y0, Real y1, Real& lo, Real& hi) {
  const Real s = half_chord(R, x);
  lo = kmath::max(y0, -s);
  hi = kmath::min(y1, s);
  return hi > lo;
}

// theta - sin(theta) for 0 <= theta <= pi: Taylor series below 1 (relative
// error < 1e-17 there; the direct form would lose theta^2/6 of its digits).
KOKKOS_INLINE_FUNCTION Real theta_minus_sin(Real t) {
  if (t >= Real(1)) return t - kmath::sin(t);
  const Real t2 = t * t;
  // t^3/3! (1 - t^2/(4*5) (1 - t^2/(6*7) (1 - ...))), nested from the inside.
  const Real den[9] = {20, 42, 72, 110, 156, 210, 272, 342, 420};
  Real r = 1;
  for (int k = 8; k >= 0; --k) r = Real(1) - t2 / den[k] * r;
  return t * t2 / Real(6) * r;
}

// Area between a chord of length c of the circle and its minor arc.
KOKKOS_INLINE_FUNCTION Real segment_area(Real R, Real c) {
  const Real q = kmath::min(c / (Real(2) * R), Real(1));
  const Real theta = Real(2) * kmath::asin(q);
  return Real(0.5) * R * R * theta_minus_sin(theta);
}

// The arc inside a first-quadrant rectangle [a0,a1] x [b0,b1] (0 <= a0, 0 <= b0):
// the circle is decreasing there, so it is one piece over x in [l, u], from
// height fl (at l) down to fu (at u); l = u when it misses the rectangle.
// Left of l the rectangle's column is full, right of u it is empty.
struct QuadArc {
  Real l, u, fl, fu;
};

KOKKOS_INLINE_FUNCTION QuadArc quadrant_arc(Real R, Real a0, Real a1, Real b0, Real b1) {
  QuadArc q{a0, a0, b0, b0};
  if (!(b0 < R) || !(a0 < R) || !(a1 > a0) || !(b1 > b0)) return q;
  const Real x_b0 = half_chord(R, b0);  // where the circle crosses y = b0
  const Real x_b1 = half_chord(R, b1);  // ... and y = b1 (0 when b1 >= R)
  q.l = kmath::clamp(x_b1, a0, a1);
  q.u = kmath::clamp(x_b0, a0, a1);
  // Heights at the ends: on a grid line they are the clamped half chord (the
  // same numbers the face apertures use, so the closure identity is exact to
  // round-off); at a breakpoint they are b1 or b0 by construction.
  q.fl = (q.l > a0) ? b1 : kmath::clamp(half_chord(R, a0), b0, b1);
  q.fu = (q.u < a1) ? b0 : kmath::clamp(half_chord(R, a1), b0, b1);
  return q;
}

// |[a0,a1] x [b0,b1] ∩ D| for a first-quadrant rectangle: full columns up to l,
// then trapezoid under the chord plus circular segment, all terms >= 0.
KOKKOS_INLINE_FUNCTION Real quadrant_area(Real R, Real a0, Real a1, Real b0, Real b1) {
  const QuadArc q = quadrant_arc(R, a0, a1, b0, b1);
  Real area = (b1 - b0) * (q.l - a0);
  if (q.u > q.l) {
    const Real w = q.u - q.l;
    area += w * Real(0.5) * ((q.fl - b0) + (q.fu - b0));
    area += segment_area(R, kmath::hypot(w, q.fl - q.fu));
  }
  return area;
}

// A rectangle's pieces on either side of an axis, folded to [lo, hi] >= 0:
// p[0] is the mirrored negative part, p[1] the positive part (empty: lo = hi).
struct Folded {
  Real lo[2], hi[2];
};

KOKKOS_INLINE_FUNCTION Folded fold(Real t0, Real t1) {
  Folded f;
  f.lo[0] = kmath::max(-t1, Real(0));
  f.hi[0] = kmath::max(-t0, Real(0));
  f.lo[1] = kmath::max(t0, Real(0));
  f.hi[1] = kmath::max(t1, Real(0));
  return f;
}

// |[x0,x1] x [y0,y1] ∩ D|, exact; mirror images give bitwise equal results.
KOKKOS_INLINE_FUNCTION Real rect_area(Real R, Real x0, Real x1, Real y0, Real y1) {
  const Folded fx = fold(x0, x1), fy = fold(y0, y1);
  Real half[2];
  for (int sy = 0; sy < 2; ++sy)
    half[sy] = quadrant_area(R, fx.lo[0], fx.hi[0], fy.lo[sy], fy.hi[sy]) +
               quadrant_area(R, fx.lo[1], fx.hi[1], fy.lo[sy], fy.hi[sy]);
  return half[0] + half[1];
}

// Area-normal of the wall inside the rectangle: ∫ n ds over the arc in
// [x0,x1] x [y0,y1], n pointing out of the disc. Over an arc piece it is the
// chord turned by -90 degrees; in the first quadrant (fl - fu, u - l).
KOKKOS_INLINE_FUNCTION Real2 rect_wall_normal(Real R, Real x0, Real x1, Real y0, Real y1) {
  const Folded fx = fold(x0, x1), fy = fold(y0, y1);
  Real nx[2], ny[2];
  for (int sy = 0; sy < 2; ++sy) {
    const QuadArc qn = quadrant_arc(R, fx.lo[0], fx.hi[0], fy.lo[sy], fy.hi[sy]);
    const QuadArc qp = quadrant_arc(R, fx.lo[1], fx.hi[1], fy.lo[sy], fy.hi[sy]);
    const Real sgn = sy == 0 ? Real(-1) : Real(1);
    nx[sy] = (qp.fl - qp.fu) - (qn.fl - qn.fu);
    ny[sy] = sgn * ((qn.u - qn.l) + (qp.u - qp.l));
  }
  return Real2{{nx[0] + nx[1], ny[0] + ny[1]}};
}

// Distance from (px, py) along a grid line to the circle, direction d = 0 -x,
// 1 +x, 2 -y, 3 +y; capped at cap; 0 when the point is not inside the disc.
KOKKOS_INLINE_FUNCTION Real wall_distance(Real R, Real px, Real py, int d, Real cap) {
  const bool along_x = d < 2;
  const Real along = along_x ? px : py;
  const Real s = half_chord(R, along_x ? py : px);
  if (!(kmath::fabs(along) < s)) return Real(0);
  const Real t = (d % 2 == 0) ? s + along : s - along;
  return kmath::min(t, cap);
}

// Area of the disc below the line y = d: R^2 (pi/2 + asin(t) + t sqrt(1-t^2)), t = d/R.
KOKKOS_INLINE_FUNCTION Real disc_area_below(Real R, Real d) {
  const Real pi = Real(3.141592653589793238462643383279502884);
  if (!(d > -R)) return Real(0);
  if (!(d < R)) return pi * R * R;
  const Real t = d / R;
  return R * R * (Real(0.5) * pi + kmath::asin(t) + t * kmath::sqrt((Real(1) - t) * (Real(1) + t)));
}

}  // namespace drum::geom
