// Residual and operator application of the viscous system (viscous_point.hpp).
#include "core/par_for.hpp"
#include "kernels/viscous/viscous_ops.hpp"

namespace drum::viscous {

void residual(const Grid& g, const ViscousCoef& c, const FaceField& x, const FaceField& b, const FaceField& r) {
  const FaceAccess xa = face_access(x);
  for (int f = 0; f < g.dim; ++f) {
    const ScalarField bf = b[f], rf = r[f];
    const IntField act = c.act[f];
    par_for("viscous::residual", g.faces(f), KOKKOS_LAMBDA(const int i, const int j, const int k) {
      rf(i, j, k) = act(i, j, k) ? bf(i, j, k) - apply_row(c, xa, f, i, j, k) : Real(0);
    });
  }
}

void apply(const Grid& g, const ViscousCoef& c, const FaceField& x, const FaceField& y) {
  const FaceAccess xa = face_access(x);
  for (int f = 0; f < g.dim; ++f) {
    const ScalarField yf = y[f];
    par_for("viscous::apply", g.faces(f), KOKKOS_LAMBDA(const int i, const int j, const int k) {
      yf(i, j, k) = apply_row(c, xa, f, i, j, k);
    });
  }
}

void compute_inv_diag(const Grid& g, const ViscousCoef& c) {
  for (int f = 0; f < g.dim; ++f) {
    const ScalarField d = c.inv_diag[f];
    const IntField act = c.act[f];
    par_for("viscous::inv_diag", g.faces(f), KOKKOS_LAMBDA(const int i, const int j, const int k) {
      if (!act(i, j, k)) { d(i, j, k) = 0; return; }
      const UnitAccess e{f, i, j, k};
      const Real a = apply_row(c, e, f, i, j, k);
      d(i, j, k) = a > 0 ? Real(1) / a : Real(0);
    });
  }
}

void compute_edge_viscosity(const Grid& g, const ViscousCoef& c) {
  const int e_lo = g.dim == 3 ? 0 : 2;
  for (int e = e_lo; e < 3; ++e) {
    const ScalarField ee = c.eta_e[e];
    Range3 r;
    for (int a = 0; a < 3; ++a) {
      const bool across = a != e && a < g.dim;
      r.lo[a] = across ? 1 : 0;
      r.hi[a] = across ? g.extent(a) : g.extent(a);
    }
    Kokkos::deep_copy(ee, Real(0));
    par_for("viscous::edge_viscosity", r, KOKKOS_LAMBDA(const int i, const int j, const int k) {
      ee(i, j, k) = edge_viscosity(c, e, i, j, k);
    });
  }
}

void smooth_colour(const Grid& g, const ViscousCoef& c, const FaceField& x, const FaceField& b, int f, int colour) {
  smooth_colour_masked(g, c, x, b, f, colour, c.act[f]);
}

void smooth_colour_masked(const Grid& g, const ViscousCoef& c, const FaceField& x, const FaceField& b, int f,
                          int colour, const IntField& mask) {
  const FaceAccess xa = face_access(x);
  const ScalarField xf = x[f], bf = b[f], d = c.inv_diag[f];
  const IntField act = c.act[f];
  const int o0 = g.offset[0] - g.ng[0], o1 = g.offset[1] - g.ng[1], o2 = g.offset[2] - g.ng[2];
  par_for("viscous::smooth_colour", g.faces(f), KOKKOS_LAMBDA(const int i, const int j, const int k) {
    if (((i + o0 + j + o1 + k + o2) & 1) != colour || !act(i, j, k) || !mask(i, j, k)) return;
    const Real r = bf(i, j, k) - apply_row(c, xa, f, i, j, k);
    xf(i, j, k) += r * d(i, j, k);
  });
}

long mark_stiff(const Grid& g, const ViscousCoef& c, int f, Real ratio, const IntField& mask, int grow) {
  const ScalarField d = c.inv_diag[f];
  const IntField act = c.act[f];
  const int dim = g.dim;
  Kokkos::deep_copy(mask, 0);
  const Range3 r = g.faces(f).grown(grow, {{1, 1, dim == 3 ? 1 : 0}});
  return long(par_sum("viscous::mark_stiff", r, KOKKOS_LAMBDA(const int i, const int j, const int k) {
    if (!act(i, j, k)) return Real(0);
    const Real dp = d(i, j, k);
    bool stiff = false;
    for (int a = 0; a < dim; ++a)
      for (int s = -1; s <= 1; s += 2) {
        int ii = i, jj = j, kk = k;
        shift(a, s, ii, jj, kk);
        if (!act(ii, jj, kk)) continue;
        const Real dq = d(ii, jj, kk);  // inverse diagonals: the ratio is symmetric
        stiff = stiff || dq > ratio * dp || dp > ratio * dq;
      }
    mask(i, j, k) = stiff ? 1 : 0;
    return stiff ? Real(1) : Real(0);
  }));
}

long mark_wall_band(const Grid& g, const ViscousCoef& c, int f, Real layers, int which, Real visc_ratio,
                    const IntField& mask, int grow) {
  const ScalarField d = c.inv_diag[f], rho = c.rho_f[f];
  const IntField act = c.act[f];
  const WallSpec w = c.walls;
  const Real inv_dt = c.inv_dt;
  const Range3 r = g.faces(f).grown(grow, {{1, 1, g.dim == 3 ? 1 : 0}});
  return long(par_sum("viscous::mark_wall_band", r, KOKKOS_LAMBDA(const int i, const int j, const int k) {
    if (!act(i, j, k) || mask(i, j, k)) return Real(0);
    // viscous-dominated row: diag > visc_ratio rho / dt
    if (!(d(i, j, k) * visc_ratio * rho(i, j, k) * inv_dt < 1)) return Real(0);
    if (!(wall_axis_distance(w, f, i, j, k, which) < layers)) return Real(0);
    mask(i, j, k) = 1;
    return Real(1);
  }));
}

}  // namespace drum::viscous
