// PLIC of the cells near the drum wall, pointwise (docs/vof.md "Cut cells").
//
// A merge group shares one alpha (merge_small_cells), so it is reconstructed
// as one region: one plane (m, a) for all its members, a solving
//   sum_members V_m(a - m . o_m) = alpha_g sum_members |P_m|,
//   alpha_g = sum |P_m| alpha_m / sum |P_m|
// (o_m the member's offset from the master, V_m and P_m its open region,
// open_polygon_point.hpp; uncut members use the rectangle formulas). With
// uniform group alpha or exact per-cell fractions of a plane, the plane comes
// out exact. Normal (default, 2D and 3D): the scheme's normal of the master's
// block, closed cells holding the mean of their open neighbours (90 degree
// contact angle). With CutMetric::wall_fit (2D): the scheme's normal and the
// ELVIRA candidates are ranked by the misfit of the block cells that are not
// in the group (their fractions in their own open regions against alpha),
// then Gauss-Newton on the angle from the best of them drives that misfit to
// zero for a line (a direction scan only where it stays large). A group that
// is a local extremum of its minority phase is carried uniform (m = 0).
#pragma once

#include "kernels/vof/normal_point.hpp"
#include "kernels/vof/open_polygon_point.hpp"
#include "kernels/vof/vof_metric.hpp"

namespace drum::vof {

// Open region of storage cell (i, j, k): false for full and closed cells and
// where the chord polygon misses more than half the open area (a wall arc
// crossing one face twice), which keep the rectangle.
KOKKOS_INLINE_FUNCTION bool cut_region(const CutMetric& met, int i, int j, int k, Poly& P) {
  const Real kap = met.kappa(i, j, k);
  if (!(kap > 0) || kap >= 1 - kCutEps) return false;
  open_polygon(met.wall, i + met.goff[0], j + met.goff[1], P);
  return P.n >= 3 && poly_area(P) >= Real(0.5) * kap;
}

// Cells whose plane the cut path makes: group members and cells whose block
// holds a cut or closed cell or a group member (whose alpha is a group mean).
template <int D>
KOKKOS_INLINE_FUNCTION bool near_wall(const CutMetric& met, int i, int j, int k) {
  if (met.owner(i, j, k) != kSelf) return true;
  const int rz = D == 3 ? 1 : 0;
  for (int r = -rz; r <= rz; ++r)
    for (int q = -1; q <= 1; ++q)
      for (int p = -1; p <= 1; ++p)
        if (met.kappa(i + p, j + q, k + r) < 1 - kCutEps || met.owner(i + p, j + q, k + r) != kSelf) return true;
  return false;
}

// The merge rule of build_merge_groups for column (gi, gj), from the wall's
// pointwise kappa (no storage: valid at any distance from the block, hence
// the same on any rank count).
KOKKOS_INLINE_FUNCTION int wall_owner(const CutMetric& met, int gi, int gj) {
  const Real kc = met.wall.column_kappa(gi, gj);
  if (!(kc > 0)) return kClosed;
  int code = kSelf;
  if (kc < met.kappa_merge) {
    Real best = 0;
    for (int q = -1; q <= 1; ++q)
      for (int p = -1; p <= 1; ++p) {
        const Real kn = met.wall.column_kappa(gi + p, gj + q);
        if (kn >= met.kappa_merge && kn > best) { best = kn; code = (p + 1) + 3 * (q + 1) + 9; }
      }
  }
  return code;
}

constexpr int kItems = 8;

// The master's 5x5 columns (regions, kappa), its 3^d block of alpha, the
// members of its group, and (2D) the fit items: every other open cell of the
// 3x3 block that is alone, and every other master there with its group
// (after a merge its alpha is the kappa-weighted mean over its members).
struct CutBlock {
  Poly P[25];  // (p+2) + 5 (q+2)
  Real area[25], kap[25];
  bool cut[25];
  bool member[27];
  Real st[27];
  Real wa, wv;  // sum kappa alpha and sum kappa over the group's members
  bool lone_box;  // the group is one uncut cell
  int nitem;
  unsigned mask[kItems];  // members of each item, bits of the 5x5 columns
  Real item_a[kItems], item_w[kItems];
};

KOKKOS_INLINE_FUNCTION int c5(int p, int q) { return (p + 2) + 5 * (q + 2); }

template <int D>
KOKKOS_INLINE_FUNCTION void build_items(const CutMetric& met, int mi, int mj, int mk, CutBlock& B) {
  B.nitem = 0;
  if (D == 3) return;
  const int gi = mi + met.goff[0], gj = mj + met.goff[1];
  for (int q = -1; q <= 1; ++q)
    for (int p = -1; p <= 1; ++p) {
      const int s = st_index(p, q, 0), code = met.owner(mi + p, mj + q, mk);
      if (B.member[s] || !(B.kap[c5(p, q)] > 0) || (code != kSelf && code != kSelf + 100)) continue;
      unsigned mask = 1u << c5(p, q);
      Real w = B.kap[c5(p, q)];
      if (code == kSelf + 100)
        for (int dq = -1; dq <= 1; ++dq)
          for (int dp = -1; dp <= 1; ++dp) {
            if ((dp == 0 && dq == 0) || wall_owner(met, gi + p + dp, gj + q + dq) != (1 - dp) + 3 * (1 - dq) + 9) continue;
            mask |= 1u << c5(p + dp, q + dq);
            w += B.kap[c5(p + dp, q + dq)];
          }
      B.mask[B.nitem] = mask;
      B.item_w[B.nitem] = w;
      B.item_a[B.nitem] = B.st[s];
      ++B.nitem;
    }
}

// The block's alpha, the group's members and sums (kappa and alpha only:
// cheap, so pure groups stop here); then the open regions of the 5x5 columns
// and the fit items, which only the groups that get a plane pay.
template <int D>
KOKKOS_INLINE_FUNCTION void block_values(const CutMetric& met, const ScalarField& alpha, int mi, int mj, int mk,
                                         bool singleton, CutBlock& B) {
  const int rz = D == 3 ? 1 : 0;
  Real sa = 0, sv = 0;
  for (int s = 0; s < 27; ++s) { B.st[s] = 0; B.member[s] = false; }
  for (int r = -rz; r <= rz; ++r)
    for (int q = -1; q <= 1; ++q)
      for (int p = -1; p <= 1; ++p) {
        const int s = st_index(p, q, r);
        const Real v = alpha(mi + p, mj + q, mk + r);
        const int code = met.owner(mi + p, mj + q, mk + r);
        B.st[s] = v;
        B.member[s] = s == 13 || (!singleton && code == (1 - p) + 3 * (1 - q) + 9 * (1 - r));
        const Real kw = met.kappa(mi + p, mj + q, mk + r);
        if (B.member[s]) { sa += kw * v; sv += kw; }
      }
  B.wa = sa;
  B.wv = sv;
}

template <int D>
KOKKOS_INLINE_FUNCTION void block_regions(const CutMetric& met, int mi, int mj, int mk, CutBlock& B) {
  for (int q = -2; q <= 2; ++q)
    for (int p = -2; p <= 2; ++p) {
      const int c = c5(p, q);
      B.kap[c] = met.kappa(mi + p, mj + q, mk);
      B.cut[c] = cut_region(met, mi + p, mj + q, mk, B.P[c]);
      B.area[c] = B.cut[c] ? poly_area(B.P[c]) : Real(1);
      if (!B.cut[c]) unit_square(B.P[c]);
    }
  int nm = 0;
  for (int s = 0; s < 27; ++s) nm += B.member[s] ? 1 : 0;
  B.lone_box = nm == 1 && !B.cut[c5(0, 0)];
  B.nitem = 0;
  if (met.wall_fit) build_items<D>(met, mi, mj, mk, B);
}

// Fraction of column (p, q) (layer offset r) of the 5x5 for the master's plane.
template <int D>
KOKKOS_INLINE_FUNCTION Real col_fraction(const CutBlock& B, int p, int q, int r, const Real m[3], Real a) {
  const int c = c5(p, q);
  const Real as = a - m[0] * p - m[1] * q - (D == 3 ? m[2] * r : Real(0));
  return B.cut[c] ? poly_volume<D>(B.P[c], m, as) / B.area[c] : cell_fraction<D>(m, as);
}

// The group's plane constant: sum kappa_m f_m(a) = sum kappa_m alpha_m, so
// exact fractions and their merged mean give the same plane.
template <int D>
KOKKOS_INLINE_FUNCTION Real group_alpha(const CutBlock& B, const Real m[3]) {
  if (B.lone_box) return cell_alpha<D>(m, B.st[13]);  // the rectangle's closed form
  Real bp[kBreakMax], lo = Real(1e300), hi = Real(-1e300);
  int n = 0, nv = 0;
  for (int s = 0; s < 27; ++s) {
    if (!B.member[s]) continue;
    const Real off[3] = {Real(s % 3 - 1), Real((s / 3) % 3 - 1), Real(s / 9 - 1)};
    const Poly& P = B.P[c5(s % 3 - 1, (s / 3) % 3 - 1)];
    nv += D == 3 ? 2 * P.n : P.n;
    poly_breaks<D>(P, m, off, bp, n);
    poly_span<D>(P, m, off, lo, hi);
  }
  auto f = [&](Real a) {
    Real v = 0;
    for (int s = 0; s < 27; ++s)
      if (B.member[s]) {
        const int p = s % 3 - 1, q = (s / 3) % 3 - 1;
        v += B.kap[c5(p, q)] * col_fraction<D>(B, p, q, s / 9 - 1, m, a);
      }
    return v;
  };
  if (nv > n) return solve_monotone(f, B.wa, lo, hi, B.wv);  // more vertices than the list holds
  return solve_piecewise<D>(f, B.wa, B.wv, bp, n);
}

// 2D: misfit of the line at angle th; its residuals in res[] when given.
KOKKOS_INLINE_FUNCTION Real cut_misfit(const CutBlock& B, Real th, Real m[3], Real& a, Real* res) {
  m[0] = kmath::cos(th);
  m[1] = kmath::sin(th);
  m[2] = 0;
  a = group_alpha<2>(B, m);
  Real e = 0;
  for (int t = 0; t < B.nitem; ++t) {
    Real v = 0;
    for (int c = 0; c < 25; ++c)
      if (B.mask[t] >> c & 1u) v += B.kap[c] * col_fraction<2>(B, c % 5 - 2, c / 5 - 2, 0, m, a);
    const Real d = v / B.item_w[t] - B.item_a[t];
    if (res) res[t] = d;
    e += d * d;
  }
  return e;
}

// Gauss-Newton on the angle from th (one-sided Jacobian from the residuals
// of the accepted point; steps halved until the misfit falls): quadratic for
// data a line reproduces exactly; stops once the step is below 1e-10 rad or
// a step gains less than 10 % (the misfit of data no line fits: Gauss-Newton
// is only linear there, and the last digits of the angle change nothing).
KOKKOS_INLINE_FUNCTION void gauss_newton_angle(const CutBlock& B, Real& th, Real& best) {
  Real mt[3], at, r0[kItems], rp[kItems], rn[kItems];
  best = cut_misfit(B, th, mt, at, r0);
  const Real dh = Real(1e-7);
  for (int it = 0; it < 10 && best > Real(1e-30); ++it) {
    cut_misfit(B, th + dh, mt, at, rp);
    Real jr = 0, jj = 0;
    for (int l = 0; l < B.nitem; ++l) {
      const Real J = (rp[l] - r0[l]) / dh;
      jr += J * r0[l];
      jj += J * J;
    }
    if (!(jj > 0)) break;
    Real step = -jr / jj, en = best;
    int h = 0;
    for (; h < 6; ++h) {
      en = cut_misfit(B, th + step, mt, at, rn);
      if (en < best) break;
      step *= Real(0.5);
    }
    if (h == 6) break;
    const bool slow = en > Real(0.9) * best;
    best = en;
    th += step;
    for (int l = 0; l < B.nitem; ++l) r0[l] = rn[l];
    if (kmath::fabs(step) < Real(1e-10) || slow) break;
  }
}

// 2D normal of the group: best start among the scheme's normal, the ELVIRA
// candidates and Youngs, then Gauss-Newton; where that still misfits (the
// block's column sums are biased next to the wall by closed cells and group
// means), a scan of all directions looks for a better basin.
KOKKOS_INLINE_FUNCTION Real cut_normal2(const CutBlock& B, const Real m0[3], Real m[3], Real& a) {
  Real th = kmath::atan2(m0[1], m0[0]), mt[3], at;
  Real best = cut_misfit(B, th, m, a, nullptr);
  for (int cand = 0; cand < 7; ++cand) {
    Real mc[3];
    if (cand < 6) elvira_candidate(B.st, cand, mc);
    else youngs_normal<2>(B.st, mc);
    if (!(kmath::fabs(mc[0]) + kmath::fabs(mc[1]) > 0)) continue;
    const Real tc = kmath::atan2(mc[1], mc[0]);
    const Real e = cut_misfit(B, tc, mt, at, nullptr);
    if (e < best) { best = e; th = tc; }
  }
  gauss_newton_angle(B, th, best);
  if (best > Real(1e-3)) {
    const Real dth = Real(6.283185307179586) / 96;
    Real ts = th, bs = Real(1e300);
    for (int t = 1; t < 96; ++t) {
      const Real e = cut_misfit(B, th + t * dth, mt, at, nullptr);
      if (e < bs) { bs = e; ts = th + t * dth; }
    }
    if (bs < best) {
      gauss_newton_angle(B, ts, bs);
      if (bs < best) { best = bs; th = ts; }
    }
  }
  return cut_misfit(B, th, m, a, nullptr);
}

// Normal and plane constant of the group of block B, in the master's local
// units, |m|_1 = 1. The normal: scheme S's on the block, whose closed cells
// hold their open neighbours' mean (the 90 degree contact angle of the
// rectangle path), or (fit, 2D) the open-region fit started from it.
template <int D, int S>
KOKKOS_INLINE_FUNCTION void block_plane(const CutBlock& B, bool fit, Real m[3], Real& a) {
  Real mb[3];
  interface_normal<D, (S == 1 || S == 3) ? 1 : 0>(B.st, mb);
  if (D == 2 && fit) {
    cut_normal2(B, mb, m, a);
  } else {
    for (int d = 0; d < 3; ++d) m[d] = mb[d];
    if (!(l1(m) > 0)) m[D - 1] = 1;  // a block without a gradient: any plane holds the group's volume
    a = group_alpha<D>(B, m);
  }
  const Real n1 = l1(m);
  for (int d = 0; d < 3; ++d) m[d] /= n1;
  a /= n1;
}

// A group whose minority phase every other open cell of the block holds
// less of (a local extremum: a grain film in the air, an air pocket in the
// bed) has no interface the block resolves: every plane that keeps the
// minority out of the neighbours fits them exactly, and the fit then lays
// it along the wall chord in a wedge that no outflow slab reaches, so it
// never leaves (docs/vof.md "Small cut cells"). Such a group is carried as
// a uniform mixture (m = 0, upwind fraction, like a pure cell).
template <int D>
KOKKOS_INLINE_FUNCTION bool unresolved_group(const CutMetric& met, int mi, int mj, int mk, const CutBlock& B,
                                             Real ag) {
  const bool grains = ag < Real(0.5);
  const Real own = grains ? ag : 1 - ag;
  const int rz = D == 3 ? 1 : 0;
  for (int r = -rz; r <= rz; ++r)
    for (int q = -1; q <= 1; ++q)
      for (int p = -1; p <= 1; ++p) {
        const int s = st_index(p, q, r);
        if (B.member[s] || !(met.kappa(mi + p, mj + q, mk + r) > 0)) continue;
        if ((grains ? B.st[s] : 1 - B.st[s]) >= own) return false;
      }
  return true;
}

// Plane (m, a) of the group whose master (or lone cell) is (i, j, k), in its
// local units. Returns false where the cell is pure or its group unresolved
// (unresolved_group; the caller stores m = 0, a = alpha). Reads the block of (i, j, k) only, so on the interior cells it
// needs one valid ghost layer; slaves copy their master's plane afterwards
// (slave_plane), once the masters' planes are halo-exchanged.
template <int D, int S>
KOKKOS_INLINE_FUNCTION bool group_plane(const CutMetric& met, const ScalarField& alpha, int i, int j, int k, Real m[3],
                                        Real& a) {
  const Real c = alpha(i, j, k);
  CutBlock B;
  block_values<D>(met, alpha, i, j, k, false, B);
  const Real ag = B.wa / B.wv;
  if (!(ag > kPureEpsN && ag < 1 - kPureEpsN)) {
    if (!(c > kPureEpsN && c < 1 - kPureEpsN)) return false;
    block_values<D>(met, alpha, i, j, k, true, B);  // a mixed cell of a pure group (unmerged start): alone
  }
  if (unresolved_group<D>(met, i, j, k, B, B.wa / B.wv)) return false;
  block_regions<D>(met, i, j, k, B);
  block_plane<D, S>(B, met.wall_fit, m, a);
  return true;
}

// The plane of slave (i, j, k): its master's (m, a) moved to the slave's
// local units; none (uniform) where the master is mixed without a plane (an
// unresolved group); where the master is pure (a pure group, or the
// unmerged start), its own plane as a lone cell if the slave is mixed.
template <int D, int S>
KOKKOS_INLINE_FUNCTION bool slave_plane(const CutMetric& met, const ScalarField& alpha, const ScalarField& pm0,
                                        const ScalarField& pm1, const ScalarField& pm2, const ScalarField& pa,
                                        int i, int j, int k, Real m[3], Real& a) {
  int p, q, r;
  unpack_offset(met.owner(i, j, k), p, q, r);
  const int mi = i + p, mj = j + q, mk = k + r;
  m[0] = pm0(mi, mj, mk);
  m[1] = pm1(mi, mj, mk);
  m[2] = D == 3 ? pm2(mi, mj, mk) : Real(0);
  if (l1(m) > 0) {
    a = pa(mi, mj, mk) + m[0] * p + m[1] * q + (D == 3 ? m[2] * r : Real(0));
    return true;
  }
  const Real cm = alpha(mi, mj, mk);
  if (cm > kPureEpsN && cm < 1 - kPureEpsN) return false;
  const Real c = alpha(i, j, k);
  if (!(c > kPureEpsN && c < 1 - kPureEpsN)) return false;
  CutBlock B;
  block_values<D>(met, alpha, i, j, k, true, B);
  block_regions<D>(met, i, j, k, B);
  block_plane<D, S>(B, met.wall_fit, m, a);
  return true;
}

}  // namespace drum::vof
