#include "kernels/vof/merge_groups.hpp"

#include "core/fields.hpp"
#include "core/kokkos_compat.hpp"
#include "core/par_for.hpp"
#include "kernels/vof/reconstruct_plic.hpp"

namespace drum::vof {

// Groups lie within one z layer: the drum's cut cells come from its circular
// cross-section alone (the end wall is a grid plane), so every layer has the
// same masters. A search across layers would tie between a cell and its
// z neighbours (equal kappa) and could pick the mirror ghost layer below the
// symmetry plane as a master, which no interior cell sums: grains were lost
// (1e-3 of the bed per step in 3D before this).
View3<int> build_merge_groups(const Grid& g, const ScalarField& kappa, Real kappa_merge) {
  View3<int> owner("vof::owner", g.extent(0), g.extent(1), g.extent(2));
  const int nx = g.extent(0), ny = g.extent(1), nz = g.extent(2), rz = 0;
  const Real km = kappa_merge;
  par_for("vof::merge_slaves", g.all_cells(), KOKKOS_LAMBDA(const int i, const int j, const int k) {
    const Real kc = kappa(i, j, k);
    if (!(kc > 0)) { owner(i, j, k) = kClosed; return; }
    int code = kSelf;
    if (kc < km) {
      Real best = 0;
      for (int r = -rz; r <= rz; ++r)
        for (int q = -1; q <= 1; ++q)
          for (int p = -1; p <= 1; ++p) {
            const int a = i + p, b = j + q, c = k + r;
            if (a < 0 || b < 0 || c < 0 || a >= nx || b >= ny || c >= nz) continue;
            const Real kn = kappa(a, b, c);
            if (kn >= km && kn > best) { best = kn; code = (p + 1) + 3 * (q + 1) + 9 * (r + 1); }
          }
    }
    owner(i, j, k) = code;
  });
  par_for("vof::merge_masters", g.all_cells(), KOKKOS_LAMBDA(const int i, const int j, const int k) {
    if (owner(i, j, k) != kSelf || !(kappa(i, j, k) >= km)) return;
    for (int r = -rz; r <= rz; ++r)
      for (int q = -1; q <= 1; ++q)
        for (int p = -1; p <= 1; ++p) {
          const int a = i + p, b = j + q, c = k + r;
          if (a < 0 || b < 0 || c < 0 || a >= nx || b >= ny || c >= nz) continue;
          if (!(kappa(a, b, c) < km)) continue;  // masters and plain cells never point anywhere
          if (owner(a, b, c) == (1 - p) + 3 * (1 - q) + 9 * (1 - r)) owner(i, j, k) = kSelf + 100;
        }
  });
  return owner;
}

long count_merged(const Grid& g, const View3<int>& owner) {
  long n = 0;
  par_reduce("vof::count_merged", g.cells(), KOKKOS_LAMBDA(const int i, const int j, const int k, long& acc) {
    const int c = owner(i, j, k);
    if (c >= 0 && c != kSelf && c != kSelf + 100) acc += 1;
  }, Kokkos::Sum<long>(n));
  return n;
}

long count_unmerged(const Grid& g, const ScalarField& kappa, const View3<int>& owner, Real kappa_merge) {
  long n = 0;
  const Real km = kappa_merge;
  par_reduce("vof::count_unmerged", g.cells(), KOKKOS_LAMBDA(const int i, const int j, const int k, long& acc) {
    const Real kc = kappa(i, j, k);
    if (kc > 0 && kc < km && owner(i, j, k) == kSelf) acc += 1;
  }, Kokkos::Sum<long>(n));
  return n;
}

void extend_into_walls(const Grid& g, const CutMetric& met, const ScalarField& alpha) {
  const ScalarField kappa = met.kappa_c;
  const int nx = g.extent(0), ny = g.extent(1), nz = g.extent(2), rz = g.dim == 3 ? 1 : 0;
  // Reads open cells only and writes closed ones: safe in place.
  par_for("vof::extend_into_walls", g.all_cells(), KOKKOS_LAMBDA(const int i, const int j, const int k) {
    if (kappa(i, j, k) > 0) return;
    Real s = 0, w = 0;
    for (int r = -rz; r <= rz; ++r)
      for (int q = -1; q <= 1; ++q)
        for (int p = -1; p <= 1; ++p) {
          const int a = i + p, b = j + q, c = k + r;
          if (a < 0 || b < 0 || c < 0 || a >= nx || b >= ny || c >= nz) continue;
          const Real kn = kappa(a, b, c);
          if (kn > 0) { s += kn * alpha(a, b, c); w += kn; }
        }
    if (w > 0) alpha(i, j, k) = s / w;
  });
}

void begin_step(const Grid& g, const ScalarField& alpha, const ScalarField& c, const ScalarField& cc,
                const ScalarField& q, const ScalarField& c0) {
  const bool species = c.size() > 0;
  par_for("vof::begin_step", g.cells(), KOKKOS_LAMBDA(const int i, const int j, const int k) {
    const Real a = alpha(i, j, k);
    cc(i, j, k) = a > Real(0.5) ? Real(1) : Real(0);
    if (species) {
      c0(i, j, k) = c(i, j, k);
      q(i, j, k) = c(i, j, k) * a;
    }
  });
}

void end_step(const Grid& g, const ScalarField& alpha, const ScalarField& q, const ScalarField& c) {
  par_for("vof::end_step", g.cells(), KOKKOS_LAMBDA(const int i, const int j, const int k) {
    const Real a = alpha(i, j, k);
    if (a > kPureEps) c(i, j, k) = q(i, j, k) / a;
  });
}

}  // namespace drum::vof
