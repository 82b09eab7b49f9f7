// Interface normals of PLIC from the 3^d block of volume fractions around a
// cell, pointwise. m points from grains to air (m ~ -grad alpha), in cell
// units; st[(p+1) + 3 (q+1) + 9 (r+1)] is alpha at offset (p, q, r).
//
// 2D: ELVIRA (Pilliod & Puckett, J. Comput. Phys. 199, 2004): six candidate
// slopes (backward, central, forward differences of the column sums along x
// and along y); the one whose plane reproduces the 3x3 block best in the L2
// sense wins, then a golden-section search of the angle around it polishes
// the fit (LVIRA, Puckett 1991). Exact for any straight line the block resolves.
// 3D: mixed Youngs-centred (Aulisa et al., J. Comput. Phys. 225, 2007): the
// three centred-column (height) candidates, the one most aligned with its own
// column axis; Youngs' gradient replaces it where that axis does not
// dominate the normal it gives (the columns are then truncated: thin or
// under-resolved features). Exact for planes whose columns are complete.
#pragma once

#include "core/types.hpp"
#include "kernels/vof/plic_point.hpp"

namespace drum::vof {

constexpr Real kPureEpsN = Real(1e-12);  // pure-cell threshold of the height ends

// Discrete choices (a sign from two column sums, the best of several
// candidates) must not switch on round-off: blocks that are symmetric by
// construction (a thin streak between full rows whose cells hold 1 - 1e-16)
// tie exactly up to the noise of their "full" cells, and a comparison
// decided by that noise flips the normal (docs/vof.md "Small cut cells", rank agreement).
// Near-ties within these margins go to the first option, so the switch lies
// away from where the data concentrate.
constexpr Real kTieSum = Real(1e-12);  // absolute, on sums of 3 (3D: 9) fractions
constexpr Real kTieRel = Real(1e-10);  // relative, on misfits
KOKKOS_INLINE_FUNCTION bool clearly_less(Real e, Real best) { return e < best * (1 - kTieRel) - Real(1e-300); }

KOKKOS_INLINE_FUNCTION int st_index(int p, int q, int r) { return (p + 1) + 3 * (q + 1) + 9 * (r + 1); }

// Youngs: -grad alpha by the 3^d-weighted (1-2-1 smoothed) centred difference.
template <int D>
KOKKOS_INLINE_FUNCTION void youngs_normal(const Real st[27], Real m[3]) {
  m[0] = m[1] = m[2] = 0;
  const int rlo = D == 3 ? -1 : 0, rhi = D == 3 ? 1 : 0;
  for (int r = rlo; r <= rhi; ++r)
    for (int q = -1; q <= 1; ++q)
      for (int p = -1; p <= 1; ++p) {
        const Real w = Real((2 - p * p) * (2 - q * q) * (D == 3 ? 2 - r * r : 1));
        const Real v = st[st_index(p, q, r)];
        m[0] -= w * p * v;
        m[1] -= w * q * v;
        m[2] -= w * r * v;
      }
}

// Mean squared misfit of the plane (m, a of the centre cell) over the 3x3 block.
KOKKOS_INLINE_FUNCTION Real elvira_misfit(const Real st[27], const Real m[3], Real a) {
  Real e = 0;
  for (int q = -1; q <= 1; ++q)
    for (int p = -1; p <= 1; ++p) {
      const Real d = cell_fraction<2>(m, a - m[0] * p - m[1] * q) - st[st_index(p, q, 0)];
      e += d * d;
    }
  return e;
}

// ELVIRA candidate cand (0..5): backward, central, forward slope of the
// column sums along x (cand < 3) or along y.
KOKKOS_INLINE_FUNCTION void elvira_candidate(const Real st[27], int cand, Real mc[3]) {
  Real hx[3], hy[3];  // column sums along y (indexed by p) and along x (by q)
  for (int t = -1; t <= 1; ++t) {
    hx[t + 1] = st[st_index(t, -1, 0)] + st[st_index(t, 0, 0)] + st[st_index(t, 1, 0)];
    hy[t + 1] = st[st_index(-1, t, 0)] + st[st_index(0, t, 0)] + st[st_index(1, t, 0)];
  }
  const Real sy = hy[0] >= hy[2] - kTieSum ? Real(1) : Real(-1);  // grains below: m_y > 0
  const Real sx = hx[0] >= hx[2] - kTieSum ? Real(1) : Real(-1);  // grains on the left: m_x > 0
  const Real* h = cand < 3 ? hx : hy;
  const int kind = cand % 3;
  const Real slope = kind == 0 ? h[1] - h[0] : (kind == 1 ? Real(0.5) * (h[2] - h[0]) : h[2] - h[1]);
  mc[2] = 0;
  if (cand < 3) { mc[0] = -slope; mc[1] = sy; } else { mc[0] = sx; mc[1] = -slope; }
}

KOKKOS_INLINE_FUNCTION void elvira_normal(const Real st[27], Real m[3]) {
  const Real c = st[st_index(0, 0, 0)];
  Real best = Real(1e300);
  m[2] = 0;
  for (int cand = 0; cand < 6; ++cand) {
    Real mc[3];
    elvira_candidate(st, cand, mc);
    const Real a = cell_alpha<2>(mc, c);
    const Real e = elvira_misfit(st, mc, a);
    if (clearly_less(e, best)) { best = e; m[0] = mc[0]; m[1] = mc[1]; }
  }
  // LVIRA-style polish: golden-section search of the angle around the best
  // candidate; taken only if it fits the block better (an exact line has
  // misfit 0 and is kept as it is).
  if (best > Real(1e-24)) {
    const Real th0 = kmath::atan2(m[1], m[0]);
    const Real gr = Real(0.6180339887498949);
    Real lo = th0 - Real(0.12), hi = th0 + Real(0.12);
    auto misfit = [&](Real th, Real* mo) {
      Real mt[3] = {kmath::cos(th), kmath::sin(th), 0};
      if (mo) { mo[0] = mt[0]; mo[1] = mt[1]; }
      return elvira_misfit(st, mt, cell_alpha<2>(mt, c));
    };
    Real x1 = hi - gr * (hi - lo), x2 = lo + gr * (hi - lo);
    Real f1 = misfit(x1, nullptr), f2 = misfit(x2, nullptr);
    for (int it = 0; it < 16; ++it) {
      if (f1 < f2) { hi = x2; x2 = x1; f2 = f1; x1 = hi - gr * (hi - lo); f1 = misfit(x1, nullptr); }
      else { lo = x1; x1 = x2; f1 = f2; x2 = lo + gr * (hi - lo); f2 = misfit(x2, nullptr); }
    }
    Real mt[3];
    const Real e = misfit(Real(0.5) * (lo + hi), mt);
    if (e < best) { m[0] = mt[0]; m[1] = mt[1]; }
  }
}

// 2D mixed Youngs-centred (Aulisa et al. 2007, as Basilisk's mycs): the
// centred height-difference normal along the dominant column direction,
// replaced by Youngs' gradient where Youngs is steeper than that direction
// allows (the columns are truncated there).
KOKKOS_INLINE_FUNCTION void myc2_normal(const Real st[27], Real m[3]) {
  auto c = [&](int p, int q) { return st[st_index(p, q, 0)]; };
  const Real ct = c(-1, 1) + c(0, 1) + c(1, 1), cb = c(-1, -1) + c(0, -1) + c(1, -1);
  const Real cr = c(1, -1) + c(1, 0) + c(1, 1), cl = c(-1, -1) + c(-1, 0) + c(-1, 1);
  Real mx = Real(0.5) * (cl - cr), my = Real(0.5) * (cb - ct);
  const bool ydom = kmath::fabs(mx) <= kmath::fabs(my);
  if (ydom) my = my > 0 ? Real(1) : Real(-1);
  else mx = mx > 0 ? Real(1) : Real(-1);
  Real my_[3];
  youngs_normal<2>(st, my_);
  const Real yx = my_[0], yy = my_[1];
  if (ydom ? kmath::fabs(yx) > kmath::fabs(mx) * kmath::fabs(yy) : kmath::fabs(yy) > kmath::fabs(my) * kmath::fabs(yx)) {
    mx = yx;
    my = yy;
  }
  m[0] = mx;
  m[1] = my;
  m[2] = 0;
}

// 2D height-function normal (e.g. Cummins et al., Comput. Struct. 83, 2005):
// along the axis `ax` that dominates a first estimate m, the grain heights
// h(t) = sum_{s=-3..3} alpha over the 7-cell columns at t = -1, 0, 1 across;
// m = (-h', sign) with h' = (h(1) - h(-1)) / 2, second-order accurate for a
// smooth interface. Used only where the height is consistent: every column
// starts full on the grain side and ends empty on the air side (and lies
// inside the storage); returns false otherwise (thin or folded features).
KOKKOS_INLINE_FUNCTION bool height_normal(const ScalarField& alpha, int i, int j, int k, Real m[3]) {
  const int ax = kmath::fabs(m[1]) >= kmath::fabs(m[0]) ? 1 : 0, tr = 1 - ax;
  const int sgn = m[ax] > 0 ? 1 : -1;  // grains on the lower side along ax when m[ax] > 0
  const int nx = int(alpha.extent(0)), ny = int(alpha.extent(1));
  Real h[3];
  for (int t = -1; t <= 1; ++t) {
    h[t + 1] = 0;
    for (int s = -3; s <= 3; ++s) {
      const int ci = i + (ax == 0 ? s : t), cj = j + (ax == 1 ? s : t);
      if (ci < 0 || cj < 0 || ci >= nx || cj >= ny) return false;
      const Real v = alpha(ci, cj, k);
      if (s == -3 * sgn && v < 1 - kPureEpsN) return false;
      if (s == 3 * sgn && v > kPureEpsN) return false;
      h[t + 1] += v;
    }
  }
  m[ax] = Real(sgn);
  m[tr] = -Real(0.5) * (h[2] - h[0]);
  m[2] = 0;
  return true;
}

// 2D MYC / ELVIRA chosen per cell (the box cases' scheme, docs/vof.md):
// mixed Youngs-centred where the interface is resolved, i.e. the 7-cell
// heights along the MYC axis are consistent (height_normal) or the three
// 3-cell columns along that axis are monotone from the grain side to the air
// side; ELVIRA with the LVIRA polish elsewhere (filaments thinner than the
// 3x3 block, folds), where a least-squares fit of the block is the better
// normal. Reads 7-cell columns: 4 ghost layers.
KOKKOS_INLINE_FUNCTION void myc_elvira_normal(const ScalarField& alpha, int i, int j, int k, const Real st[27],
                                              Real m[3]) {
  myc2_normal(st, m);
  Real mh[3] = {m[0], m[1], m[2]};
  if (height_normal(alpha, i, j, k, mh)) return;
  const int ax = kmath::fabs(m[1]) >= kmath::fabs(m[0]) ? 1 : 0;
  const int sg = m[ax] > 0 ? 1 : -1;  // grains on the lower side along ax when sg = 1
  bool monotone = true;
  for (int t = -1; t <= 1; ++t) {
    auto at = [&](int s) { return ax == 1 ? st[st_index(t, s, 0)] : st[st_index(s, t, 0)]; };
    monotone = monotone && at(-sg) >= at(0) && at(0) >= at(sg);
  }
  if (!monotone) elvira_normal(st, m);
}

// Centred-column candidate with columns along axis `ax` (3D).
KOKKOS_INLINE_FUNCTION void column_normal(const Real st[27], int ax, Real m[3]) {
  const int a1 = (ax + 1) % 3, a2 = (ax + 2) % 3;
  auto at = [&](int along, int o1, int o2) {
    int o[3];
    o[ax] = along; o[a1] = o1; o[a2] = o2;
    return st[st_index(o[0], o[1], o[2])];
  };
  auto height = [&](int o1, int o2) { return at(-1, o1, o2) + at(0, o1, o2) + at(1, o1, o2); };
  Real lower = 0, upper = 0;
  for (int o2 = -1; o2 <= 1; ++o2)
    for (int o1 = -1; o1 <= 1; ++o1) { lower += at(-1, o1, o2); upper += at(1, o1, o2); }
  m[ax] = lower >= upper ? Real(1) : Real(-1);
  m[a1] = -Real(0.5) * (height(1, 0) - height(-1, 0));
  m[a2] = -Real(0.5) * (height(0, 1) - height(0, -1));
}

KOKKOS_INLINE_FUNCTION Real l1(const Real m[3]) { return kmath::fabs(m[0]) + kmath::fabs(m[1]) + kmath::fabs(m[2]); }

KOKKOS_INLINE_FUNCTION void myc_normal(const Real st[27], Real m[3]) {
  Real best = -1;
  for (int ax = 0; ax < 3; ++ax) {
    Real mc[3];
    column_normal(st, ax, mc);
    const Real own = kmath::fabs(mc[ax]) / l1(mc);
    if (own > best) { best = own; m[0] = mc[0]; m[1] = mc[1]; m[2] = mc[2]; }
  }
  // The chosen columns are complete only if their axis dominates the normal
  // they produce (|m_ax| >= the other components); otherwise the heights are
  // truncated and Youngs' gradient is the better estimate.
  Real mx = 0;
  for (int a = 0; a < 3; ++a) mx = kmath::max(mx, kmath::fabs(m[a]));
  if (best * l1(m) < mx * (1 - Real(1e-12))) {
    Real my[3];
    youngs_normal<3>(st, my);
    if (l1(my) > 0) { m[0] = my[0]; m[1] = my[1]; m[2] = my[2]; }
  }
}

// S (2D only): 0 ELVIRA + LVIRA polish, 1 mixed Youngs-centred (2: ELVIRA
// here, heights replace it in the caller where consistent).
template <int D, int S = 0>
KOKKOS_INLINE_FUNCTION void interface_normal(const Real st[27], Real m[3]) {
  if (D == 2 && (S == 1 || S == 3)) myc2_normal(st, m);
  else if (D == 2) elvira_normal(st, m);
  else myc_normal(st, m);
  const Real s = l1(m);
  if (s > 0) for (int k = 0; k < 3; ++k) m[k] /= s;
  else { m[0] = 1; m[1] = m[2] = 0; }  // symmetric block: any plane conserves
}

}  // namespace drum::vof
