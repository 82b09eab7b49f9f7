// Helpers of the viscous tests: grids, host-side filling of face and cell
// fields from functions of position, error norms over the unknown faces.
#pragma once

#include <cmath>
#include <functional>
#include <memory>
#include <utility>
#include <algorithm>

#include "core/decomposition.hpp"
#include "core/viscous/viscous_solver.hpp"

namespace drum::viscous::test {

using FaceFn = std::function<Real(int f, Real x, Real y, Real z)>;
using CellFn = std::function<Real(Real x, Real y, Real z)>;

// Drum grid: N cells across the diameter, nz cells of h in z (3D).
inline std::unique_ptr<Decomposition> drum_decomposition(MPI_Comm comm, int dim, int N, Real R, int nz = 1,
                                                         Int3 dims = {{0, 0, 0}}) {
  const Real h = 2 * R / N;
  const Grid g = make_global_grid(dim, {{N, N, dim == 3 ? nz : 1}}, h, {{-R, -R, 0}});
  return std::make_unique<Decomposition>(comm, g, Int3{{0, 0, 0}}, dims);
}

inline Real face_pos(const Grid& g, int f, int a, int i) {
  return a == f ? g.face_coord(a, i) : g.cell_centre(a, i);
}

inline void fill_faces(const Grid& g, FaceField& u, const FaceFn& fn) {
  for (int f = 0; f < g.dim; ++f) {
    auto h = Kokkos::create_mirror_view(u[f]);
    for (int k = 0; k < int(h.extent(2)); ++k)
      for (int j = 0; j < int(h.extent(1)); ++j)
        for (int i = 0; i < int(h.extent(0)); ++i)
          h(i, j, k) = fn(f, face_pos(g, f, 0, i), face_pos(g, f, 1, j), g.dim == 3 ? face_pos(g, f, 2, k) : 0);
    Kokkos::deep_copy(u[f], h);
  }
}

inline void fill_cells(const Grid& g, ScalarField& c, const CellFn& fn) {
  auto h = Kokkos::create_mirror_view(c);
  for (int k = 0; k < int(h.extent(2)); ++k)
    for (int j = 0; j < int(h.extent(1)); ++j)
      for (int i = 0; i < int(h.extent(0)); ++i)
        h(i, j, k) = fn(g.cell_centre(0, i), g.cell_centre(1, j), g.dim == 3 ? g.cell_centre(2, k) : 0);
  Kokkos::deep_copy(c, h);
}

struct Norms {
  Real l1 = 0, max = 0;  // l1 = sum |e| h^dim / sum h^dim over unknown faces
  long count = 0;
};

// Error of u against fn on the owned unknown faces (global).
inline Norms face_error(const Decomposition& dec, const ViscousSolver& s, const FaceField& u, const FaceFn& fn) {
  const Grid& g = s.grid(0);
  Norms n;
  for (int f = 0; f < g.dim; ++f) {
    auto uh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u[f]);
    auto ah = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.coef(0).act[f]);
    const Range3 r = g.cells();
    for (int k = r.lo[2]; k < r.hi[2]; ++k)
      for (int j = r.lo[1]; j < r.hi[1]; ++j)
        for (int i = r.lo[0]; i < r.hi[0]; ++i) {
          if (!ah(i, j, k)) continue;
          const Real e = std::fabs(uh(i, j, k) - fn(f, face_pos(g, f, 0, i), face_pos(g, f, 1, j),
                                                    g.dim == 3 ? face_pos(g, f, 2, k) : 0));
          n.l1 += e;
          n.max = std::max(n.max, e);
          ++n.count;
        }
  }
  n.l1 = dec.sum(n.l1);
  n.max = dec.max(n.max);
  n.count = dec.sum(n.count);
  n.l1 /= Real(n.count);
  return n;
}

// Fill level of a flat bed: the height d with (area of the disc below d) =
// fill pi R^2, by bisection.
inline Real fill_level(Real R, Real fill) {
  Real lo = -R, hi = R;
  for (int it = 0; it < 200; ++it) {
    const Real d = (lo + hi) / 2;
    const Real A = d * std::sqrt(R * R - d * d) + R * R * std::asin(d / R) + M_PI * R * R / 2;
    (A / (M_PI * R * R) < fill ? lo : hi) = d;
  }
  return (lo + hi) / 2;
}

// The santos-like drum of the cycle bound: flat sharp bed at fill 0.314,
// eta 1550 / 1.8e-5, rho 1476 / 1.2, arithmetic face density.
struct BedProblem {
  Real R = 0.0975, omega = 1.45, fill = 0.314, dt = 0.01;
  Real eta_bed = 1550, eta_air = 1.8e-5, rho_bed = 1476, rho_air = 1.2;
};

inline void bed_coefficients(const Grid& g, const BedProblem& p, FaceField& rho_f, ScalarField& eta) {
  const Real yf = fill_level(p.R, p.fill);
  fill_cells(g, eta, [&](Real, Real y, Real) { return y < yf ? p.eta_bed : p.eta_air; });
  fill_faces(g, rho_f, [&](int f, Real x, Real y, Real) {
    (void)x;
    if (f != 1) return y < yf ? p.rho_bed : p.rho_air;
    const Real ylo = y - g.h / 2, yhi = y + g.h / 2;  // the two cells of a y face
    return Real(0.5) * ((ylo < yf ? p.rho_bed : p.rho_air) + (yhi < yf ? p.rho_bed : p.rho_air));
  });
}

// The start of one implicit step of that bed (no pressure): u^n = Omega x r,
// rhs = rho_f u^n / dt + rho_f g.
inline void bed_step_fields(const Grid& g, const BedProblem& p, FaceField& u, FaceField& rhs) {
  auto rigid = [&](int f, Real x, Real y) { return f == 0 ? -p.omega * y : (f == 1 ? p.omega * x : 0.0); };
  fill_faces(g, u, [&](int f, Real x, Real y, Real) { return rigid(f, x, y); });
  fill_faces(g, rhs, [&](int f, Real x, Real y, Real) {
    const Real yf = fill_level(p.R, p.fill);
    Real rho = y < yf ? p.rho_bed : p.rho_air;
    if (f == 1) rho = 0.5 * ((y - g.h / 2 < yf ? p.rho_bed : p.rho_air) + (y + g.h / 2 < yf ? p.rho_bed : p.rho_air));
    return rho * rigid(f, x, y) / p.dt + (f == 1 ? -9.81 * rho : 0.0);
  });
}

// Over the faces of g: max |a - b| and max |b| (host copies: tests only).
inline std::pair<Real, Real> max_face_diff(const Grid& g, const FaceField& a, const FaceField& b) {
  Real d = 0, m = 0;
  for (int f = 0; f < g.dim; ++f) {
    auto ah = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a[f]);
    auto bh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b[f]);
    const Range3 r = g.faces(f);
    for (int k = r.lo[2]; k < r.hi[2]; ++k)
      for (int j = r.lo[1]; j < r.hi[1]; ++j)
        for (int i = r.lo[0]; i < r.hi[0]; ++i) {
          d = std::max(d, std::fabs(ah(i, j, k) - bh(i, j, k)));
          m = std::max(m, std::fabs(bh(i, j, k)));
        }
  }
  return {d, m};
}

}  // namespace drum::viscous::test

namespace drum::viscous::test {

// The bed of a developed rolling flow: a flowing layer of depth `layer` under
// the free surface sheared at gd, where eta = min(mu_2 p / gd, eta_max) with
// the hydrostatic p (so eta -> 0 at the surface), on a plug at eta_max. The
// two jumps of the real steps: 1e8 at the surface, ~1e3 at the plug's edge.
struct LayeredBed {
  BedProblem bed;
  Real layer = 0.02, gd = 10, mu_2 = 0.55, g = 9.81;
};

inline void layered_coefficients(const Grid& g, const LayeredBed& p, FaceField& rho_f, ScalarField& eta) {
  const BedProblem& b = p.bed;
  const Real ys = fill_level(b.R, b.fill);
  bed_coefficients(g, b, rho_f, eta);
  fill_cells(g, eta, [&](Real, Real y, Real) {
    if (y >= ys) return b.eta_air;
    const Real depth = ys - y;
    if (depth > p.layer) return b.eta_bed;
    return std::min(p.mu_2 * b.rho_bed * p.g * depth / p.gd, b.eta_bed);
  });
}

// {max |a - b|, max |b|} over the faces of every block of par (global): a on
// the parallel blocks, b on the one serial block gs (the same global grid).
inline std::pair<Real, Real> rank_difference(const Decomposition& par, const FaceField& a, const Grid& gs,
                                             const FaceField& b) {
  const Grid& gp = par.local_grid();
  Real diff = 0, scale = 0;
  for (int f = 0; f < gp.dim; ++f) {
    auto ah = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a[f]);
    auto bh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b[f]);
    const Range3 r = gp.faces(f);
    for (int k = r.lo[2]; k < r.hi[2]; ++k)
      for (int j = r.lo[1]; j < r.hi[1]; ++j)
        for (int i = r.lo[0]; i < r.hi[0]; ++i) {
          const Real v = bh(gp.global_index(0, i) + gs.ng[0], gp.global_index(1, j) + gs.ng[1],
                            gp.global_index(2, k) + gs.ng[2]);
          diff = std::max(diff, std::fabs(ah(i, j, k) - v));
          scale = std::max(scale, std::fabs(v));
        }
  }
  return {par.max(diff), par.max(scale)};
}

}  // namespace drum::viscous::test
