// The cell metric the VoF kernels are templated on (STYLE.md: cut cells are
// a metric). A box scene passes BoxMetric, whose kappa and apertures are the
// constant 1 the compiler folds away, so box cases pay nothing for cut
// cells; a drum passes CutMetric with the open volume fraction kappa of
// every cell and the aperture of every face (core/geometry).
//
// Small cut cells are merged (docs/vof.md): a cell with kappa < kappa_merge
// is a "slave" of its most open neighbour in the 3^d block (the "master");
// after every sweep a group shares one alpha, (sum of granular volumes) /
// (sum of open volumes), so no small volume ever divides a flux. owner holds
// for every cell the offset to its master packed as (p+1) + 3(q+1) + 9(r+1)
// (13 = itself, -1 = closed cell).
#pragma once

#include "core/geometry/drum_metric.hpp"
#include "core/kokkos_compat.hpp"
#include "core/types.hpp"

namespace drum::vof {

constexpr int kSelf = 13;
constexpr int kClosed = -1;
constexpr Real kCutEps = Real(1e-12);  // kappa above 1 - kCutEps: a full cell

struct BoxMetric {
  static constexpr bool cut = false;
  static constexpr Real kappa_merge = 0;
  KOKKOS_INLINE_FUNCTION Real kappa(int, int, int) const { return 1; }
  KOKKOS_INLINE_FUNCTION Real aperture(int, int, int, int) const { return 1; }
  KOKKOS_INLINE_FUNCTION int owner_code(int, int, int) const { return kSelf; }
};

struct CutMetric {
  static constexpr bool cut = true;
  ScalarField kappa_c;       // open volume fraction per cell (ghosts included)
  ScalarField ap[3];         // aperture per face family
  View3<int> owner;          // merge groups (see above)
  Real kappa_merge = Real(0.5);
  // PLIC in the open polygon of cut cells (open_polygon_point.hpp): the
  // wall's pointwise description and the storage -> global index offsets.
  bool open_poly = false;
  // 2D group normals fitted to the block in the open regions (exact for
  // lines) instead of the scheme's normal with the walls' contact-angle
  // values (VofOptions::wall_fit).
  bool wall_fit = false;
  geom::DrumMetric wall;
  int goff[3] = {0, 0, 0};
  KOKKOS_INLINE_FUNCTION int owner_code(int i, int j, int k) const { return owner(i, j, k); }
  KOKKOS_INLINE_FUNCTION Real kappa(int i, int j, int k) const { return kappa_c(i, j, k); }
  KOKKOS_INLINE_FUNCTION Real aperture(int f, int i, int j, int k) const { return ap[f](i, j, k); }
};

KOKKOS_INLINE_FUNCTION void unpack_offset(int code, int& p, int& q, int& r) {
  p = code % 3 - 1;
  q = (code / 3) % 3 - 1;
  r = code / 9 - 1;
}

// Open volume V (units of h^d) and the volumes entering and leaving (units
// of h^d per unit cfl_scale) through the faces of family `axis` of the merge
// group of cell (i, j, k): the group's own volume for boundedness, since the
// merge shares alpha over the group (docs/vof.md). Faces between members
// count too (a conservative over-estimate). Cells outside the storage are
// skipped (a ghost group cut by the storage edge then counts less, which
// only matters for ghost donors that no interior cell reads).
KOKKOS_INLINE_FUNCTION void cell_flow(const CutMetric& met, const ScalarField& u, int axis, int i, int j, int k,
                                      Real& in, Real& out) {
  const int ei = axis == 0, ej = axis == 1, ek = axis == 2;
  const Real ql = u(i, j, k) * met.aperture(axis, i, j, k);
  const Real qh = u(i + ei, j + ej, k + ek) * met.aperture(axis, i + ei, j + ej, k + ek);
  in = kmath::max(ql, Real(0)) + kmath::max(-qh, Real(0));
  out = kmath::max(-ql, Real(0)) + kmath::max(qh, Real(0));
}

KOKKOS_INLINE_FUNCTION void group_flow(const CutMetric& met, const ScalarField& u, int axis, int i, int j, int k,
                                       Real& V, Real& in, Real& out) {
  const int code = met.owner(i, j, k);
  if (code == kSelf || code == kClosed) {
    V = code == kSelf ? met.kappa(i, j, k) : Real(0);
    cell_flow(met, u, axis, i, j, k, in, out);
    return;
  }
  int mi = i, mj = j, mk = k;
  if (code != kSelf + 100) {
    int p, q, r;
    unpack_offset(code, p, q, r);
    mi += p; mj += q; mk += r;
  }
  const int nx = int(met.owner.extent(0)), ny = int(met.owner.extent(1)), nz = int(met.owner.extent(2));
  const int rz = nz > 1 ? 1 : 0;
  const int ei = axis == 0, ej = axis == 1, ek = axis == 2;
  V = in = out = 0;
  for (int r = -rz; r <= rz; ++r)
    for (int q = -1; q <= 1; ++q)
      for (int p = -1; p <= 1; ++p) {
        const int ci = mi + p, cj = mj + q, ck = mk + r;
        if (ci < 0 || cj < 0 || ck < 0 || ci + ei >= nx || cj + ej >= ny || ck + ek >= nz) continue;
        const bool member = (p == 0 && q == 0 && r == 0) || met.owner(ci, cj, ck) == (1 - p) + 3 * (1 - q) + 9 * (1 - r);
        if (!member) continue;
        Real a, b;
        cell_flow(met, u, axis, ci, cj, ck, a, b);
        V += met.kappa(ci, cj, ck);
        in += a;
        out += b;
      }
}

}  // namespace drum::vof
