// Implicit viscous operator on the staggered MAC grid, pointwise.
//
//   A u = (rho_f / dt) u - div(2 eta D(u)),   D = (grad u + grad u^T) / 2
//
// Row of face family f at face p (u on x faces, v on y, w on z):
//   F_f(p) = [s_ff(p) - s_ff(p - e_f)] / h + sum_{a != f} [s_fa(p + e_a) - s_fa(p)] / h
//   s_ff(cell c) = 2 eta_c(c) d_f u_f        (normal stress at cell centres)
//   s_fa(edge q) = eta_e(q) (d_a u_f + d_f u_a)  (shear stress on the edges
//                  parallel to the third axis; 2D: the cell corners)
// Every one-sided difference d_a u_f between faces q - e_a and q knows the
// wall (Gibou/Shortley-Weller ghost closure, second order in the solution):
// the velocity is the DEVIATION from the wall's rigid motion (u' = u -
// Omega x r, which has D = 0 exactly), so a wall at distance theta h from
// the active face p reads d = (0 - u'_p) / (+-theta h); a symmetry plane
// (theta < 0) reads d = 0 (zero normal gradient). Inactive faces (centre
// outside the fluid, on a wall, on the symmetry plane) hold u' = 0.
//
// Edge viscosity: the mean of the open cells around the edge, arithmetic
// by default, harmonic as an option (edge_mean). For the 1e8 jump at the
// granular free surface the choice matters: the harmonic mean makes every
// edge touching an air cell air-like, so the top cell row of the bed loses
// its shear coupling to the rows below it and (measured, docs/viscous.md)
// the multigrid needs 51 instead of 12 cycles at N = 64; the arithmetic
// mean is the mixture rule of the cell viscosity (eta = alpha eta_g + (1 -
// alpha) eta_air) and carries the shear stress on the bed's side, at the
// price of an O(h) air skin moving with the bed - the order of the VoF
// interface position itself. Normal stresses use the cell's own eta.
#pragma once

#include "core/kokkos_compat.hpp"
#include "core/types.hpp"
#include "kernels/viscous/viscous_wall_point.hpp"

namespace drum::viscous {

// Coefficients of the operator on one block of one level (trivially
// copyable: kernels capture it by value). Edge family e holds the edges
// parallel to axis e (2D: e = 2 only). wall_theta(walls, f, i,j,k, d): d = 2a (-a) or
// 2a+1 (+a); theta in (0, 1] = Dirichlet distance in units of h (1 = the
// regular neighbour), < 0 = symmetry/free-slip mirror.
struct ViscousCoef {
  int dim = 2;
  Real h = 1;
  Real inv_dt = 0;
  IntField act[3];          // 1 where the face is an unknown
  WallSpec walls;           // wall distances per face and direction (wall_theta)
  ScalarField rho_f[3];     // face density
  ScalarField eta_c;        // cell viscosity
  ScalarField eta_e[3];     // edge viscosity (mean of the open cells)
  IntField open_c;          // 1 where the cell carries fluid (kappa > 0)
  ScalarField inv_diag[3];  // 1 / diagonal of A (0 on inactive faces)
  int edge_mean = 1;         // 1 arithmetic (default), 0 harmonic
  Real cross_theta_min = 0;  // floor of theta in the cross differences (see shear_stress)
  int plane_shear = 1;       // 1: no inward fallback on a box side's plane (on_box_side)
};

KOKKOS_FORCEINLINE_FUNCTION void shift(int a, int s, int& i, int& j, int& k) {
  if (a == 0) i += s; else if (a == 1) j += s; else k += s;
}

// Difference quotient of family f along axis a between faces q - e_a and q.
template <class X>
KOKKOS_FORCEINLINE_FUNCTION Real face_diff(const ViscousCoef& c, const X& x, int f, int a, int i, int j, int k,
                                      Real th_min = 0) {
  int im = i, jm = j, km = k;
  shift(a, -1, im, jm, km);
  const bool ap = c.act[f](i, j, k) != 0, am = c.act[f](im, jm, km) != 0;
  if (ap && am) return (x(f, i, j, k) - x(f, im, jm, km)) / c.h;
  if (ap) {
    const Real th = wall_theta(c.walls, f, i, j, k, 2 * a);
    return th < 0 ? Real(0) : x(f, i, j, k) / (kmath::max(th, th_min) * c.h);
  }
  if (am) {
    const Real th = wall_theta(c.walls, f, im, jm, km, 2 * a + 1);
    return th < 0 ? Real(0) : -x(f, im, jm, km) / (kmath::max(th, th_min) * c.h);
  }
  return Real(0);
}

// Shear stress s_fa on the edge q (edge family 3 - f - a) as seen by the
// row of family f whose face lies on the side `inward` (+1 or -1) of q
// along a. If both a-faces of the cross difference d_f u_a lie beyond the
// wall, the cross difference is taken on the next edge inward (constant
// extrapolation over h: an O(h) stress error, like the one-sided closure;
// dropping it would be an O(1) stress error and a first-order solution).
// Not on a box side's plane (the symmetry plane, the end wall): the faces
// there hold u'_a = 0 along the plane, so d_f u_a = 0 there exactly.
template <class X>
KOKKOS_FORCEINLINE_FUNCTION Real shear_stress(const ViscousCoef& c, const X& x, int f, int a, int i, int j, int k,
                                         int inward) {
  const Real eta = c.eta_e[3 - f - a](i, j, k);
  if (eta == Real(0)) return Real(0);
  int im = i, jm = j, km = k;
  shift(f, -1, im, jm, km);
  Real cross;
  const int q[3] = {i, j, k};
  if (c.act[a](i, j, k) == 0 && c.act[a](im, jm, km) == 0 && !(c.plane_shear && on_box_side(c.walls, a, q[a]))) {
    int ii = i, jj = j, kk = k;
    shift(a, inward, ii, jj, kk);
    cross = face_diff(c, x, a, f, ii, jj, kk, c.cross_theta_min);
  } else {
    cross = face_diff(c, x, a, f, i, j, k, c.cross_theta_min);
  }
  return eta * (face_diff(c, x, f, a, i, j, k) + cross);
}

// Normal stress s_ff in the cell c (between faces c and c + e_f).
template <class X>
KOKKOS_FORCEINLINE_FUNCTION Real normal_stress(const ViscousCoef& c, const X& x, int f, int i, int j, int k) {
  int ip = i, jp = j, kp = k;
  shift(f, 1, ip, jp, kp);
  return Real(2) * c.eta_c(i, j, k) * face_diff(c, x, f, f, ip, jp, kp);
}

// div(2 eta D(x)) at face p of family f (an active face).
template <class X>
KOKKOS_FORCEINLINE_FUNCTION Real viscous_force(const ViscousCoef& c, const X& x, int f, int i, int j, int k) {
  int im = i, jm = j, km = k;
  shift(f, -1, im, jm, km);
  Real F = normal_stress(c, x, f, i, j, k) - normal_stress(c, x, f, im, jm, km);
  for (int a = 0; a < c.dim; ++a) {
    if (a == f) continue;
    int ip = i, jp = j, kp = k;
    shift(a, 1, ip, jp, kp);
    F += shear_stress(c, x, f, a, ip, jp, kp, -1) - shear_stress(c, x, f, a, i, j, k, +1);
  }
  return F / c.h;
}

// (A x)_f at face p: identity on inactive faces.
template <class X>
KOKKOS_INLINE_FUNCTION Real apply_row(const ViscousCoef& c, const X& x, int f, int i, int j, int k) {
  if (c.act[f](i, j, k) == 0) return x(f, i, j, k);
  return c.rho_f[f](i, j, k) * c.inv_dt * x(f, i, j, k) - viscous_force(c, x, f, i, j, k);
}

// Accessor over the face components of a vector (captured by value).
struct FaceAccess {
  ScalarField comp[3];
  KOKKOS_INLINE_FUNCTION Real operator()(int f, int i, int j, int k) const { return comp[f](i, j, k); }
};

// The unit vector of one face: apply_row on it gives the diagonal of A.
struct UnitAccess {
  int f0, i0, j0, k0;
  KOKKOS_INLINE_FUNCTION Real operator()(int f, int i, int j, int k) const {
    return (f == f0 && i == i0 && j == j0 && k == k0) ? Real(1) : Real(0);
  }
};

// Mean (arithmetic or harmonic, c.edge_mean) of the open cells around edge
// (i,j,k) of family e; harmonic: 0 if a neighbour has eta = 0; 0 if no cell is open.
KOKKOS_INLINE_FUNCTION Real edge_viscosity(const ViscousCoef& c, int e, int i, int j, int k) {
  const int a = e == 0 ? 1 : 0, b = e == 2 ? 1 : 2;
  const int nb = (b < c.dim) ? 2 : 1;
  int n = 0;
  Real inv = 0;
  for (int sb = 0; sb < nb; ++sb)
    for (int sa = 0; sa < 2; ++sa) {
      int ii = i, jj = j, kk = k;
      shift(a, -sa, ii, jj, kk);
      if (nb == 2) shift(b, -sb, ii, jj, kk);
      if (c.open_c(ii, jj, kk) == 0) continue;
      const Real eta = c.eta_c(ii, jj, kk);
      ++n;
      if (c.edge_mean == 1) { inv += eta; continue; }
      if (!(eta > Real(0))) return Real(0);
      inv += Real(1) / eta;
    }
  if (c.edge_mean == 1) return n > 0 ? inv / Real(n) : Real(0);
  return n > 0 ? Real(n) / inv : Real(0);
}

}  // namespace drum::viscous
