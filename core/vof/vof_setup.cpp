#include "core/vof/vof_setup.hpp"

#include <cmath>

#include "core/par_for.hpp"
#include "kernels/vof/plic_point.hpp"

namespace drum::vof {

namespace {

// Fraction of the box [x0, x0 + hs]^d with phi < 0, phi replaced by its
// tangent plane at the box centre.
template <int D>
Real sub_fraction(const LevelSet& phi, const Real x0[3], Real hs) {
  Real xc[3] = {x0[0] + hs / 2, x0[1] + hs / 2, D == 3 ? x0[2] + hs / 2 : x0[2]};
  const Real pc = phi(xc[0], xc[1], xc[2]);
  const Real eps = hs * Real(1e-3);
  Real m[3] = {0, 0, 0}, mc = 0;
  for (int a = 0; a < D; ++a) {
    Real xp[3] = {xc[0], xc[1], xc[2]}, xm[3] = {xc[0], xc[1], xc[2]};
    xp[a] += eps;
    xm[a] -= eps;
    m[a] = (phi(xp[0], xp[1], xp[2]) - phi(xm[0], xm[1], xm[2])) / (2 * eps) * hs;  // per unit xi
    mc += m[a] * Real(0.5);
  }
  return cell_fraction<D>(m, mc - pc);
}

}  // namespace

void init_fraction(const Grid& g, const ScalarField& alpha, const LevelSet& phi, int sub) {
  auto a_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), alpha);
  const Range3 r = g.cells();
  const Real hs = g.h / sub;
  const int sz = g.dim == 3 ? sub : 1;
  for (int k = r.lo[2]; k < r.hi[2]; ++k)
    for (int j = r.lo[1]; j < r.hi[1]; ++j)
      for (int i = r.lo[0]; i < r.hi[0]; ++i) {
        const Real x = g.face_coord(0, i), y = g.face_coord(1, j), z = g.dim == 3 ? g.face_coord(2, k) : 0;
        // Far from the interface the cell is pure: one test at the centre.
        const Real pc = phi(x + g.h / 2, y + g.h / 2, g.dim == 3 ? z + g.h / 2 : 0);
        if (std::fabs(pc) > Real(1.01) * g.h * (g.dim == 3 ? std::sqrt(3.0) : std::sqrt(2.0)) / 2 + 2 * g.h) {
          a_h(i, j, k) = pc < 0 ? 1 : 0;
          continue;
        }
        Real s = 0;
        for (int c = 0; c < sz; ++c)
          for (int b = 0; b < sub; ++b)
            for (int a = 0; a < sub; ++a) {
              const Real x0[3] = {x + a * hs, y + b * hs, z + c * hs};
              s += g.dim == 3 ? sub_fraction<3>(phi, x0, hs) : sub_fraction<2>(phi, x0, hs);
            }
        a_h(i, j, k) = s / (Real(sub) * sub * sz);
      }
  Kokkos::deep_copy(alpha, a_h);
}

void stream_velocity(const Grid& g, FaceField& u, const StreamFunction& psi) {
  for (int f = 0; f < 2; ++f) {
    auto u_h = Kokkos::create_mirror_view(u[f]);
    for (int j = 0; j < int(u_h.extent(1)); ++j)
      for (int i = 0; i < int(u_h.extent(0)); ++i) {
        const Real x = g.face_coord(0, i), y = g.face_coord(1, j);
        // x face (i, j) spans (x, y)..(x, y + h); y face spans (x, y)..(x + h, y).
        u_h(i, j, 0) = f == 0 ? (psi(x, y + g.h) - psi(x, y)) / g.h : -(psi(x + g.h, y) - psi(x, y)) / g.h;
      }
    Kokkos::deep_copy(u[f], u_h);
  }
}

void scale_velocity(const Grid& g, const FaceField& u0, Real s, FaceField& u) {
  for (int f = 0; f < g.dim; ++f) {
    const ScalarField a = u0[f], b = u[f];
    par_for("vof::scale_velocity", g.all_faces(f), KOKKOS_LAMBDA(const int i, const int j, const int k) {
      b(i, j, k) = s * a(i, j, k);
    });
  }
}

FractionError fraction_error(const Decomposition& dec, const ScalarField& alpha, const ScalarField& ref) {
  const Grid& g = dec.local_grid();
  const Real hd = g.cell_volume();
  FractionError e;
  e.l1 = dec.sum(par_sum("vof::error_l1", g.cells(), KOKKOS_LAMBDA(const int i, const int j, const int k) {
    return kmath::fabs(alpha(i, j, k) - ref(i, j, k)) * hd;
  }));
  e.l2 = std::sqrt(dec.sum(par_sum("vof::error_l2", g.cells(), KOKKOS_LAMBDA(const int i, const int j, const int k) {
    const Real d = alpha(i, j, k) - ref(i, j, k);
    return d * d * hd;
  })));
  Real mx = 0;
  par_reduce("vof::error_max", g.cells(), KOKKOS_LAMBDA(const int i, const int j, const int k, Real& acc) {
    const Real d = kmath::fabs(alpha(i, j, k) - ref(i, j, k));
    if (d > acc) acc = d;
  }, Kokkos::Max<Real>(mx));
  e.max = dec.max(mx);
  return e;
}

}  // namespace drum::vof

#include <vector>

#include "core/geometry/cut_cell_geometry.hpp"

namespace drum::vof {

void drum_rotation_velocity(const Grid& g, const CutCellGeometry& geo, const DrumShape& shape, Real omega,
                            FaceField& u) {
  const Real R = shape.radius, h = g.h, psi_wall = -omega * R * R / 2;
  const int nvx = g.extent(0) + 1, nvy = g.extent(1) + 1;
  std::vector<char> wall_vertex(size_t(nvx) * nvy, 0);
  auto ap0 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), geo.aperture[0]);
  auto ap1 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), geo.aperture[1]);
  // Open part [lo, hi] of the segment c + [0, h] at distance d from the axis.
  auto clip = [&](Real d, Real c, Real& lo, Real& hi) {
    const Real yc = std::sqrt(std::max(R * R - d * d, Real(0)));
    lo = std::max(c, -yc);
    hi = std::min(c + h, yc);
    return hi > lo;
  };
  for (int pass = 0; pass < 2; ++pass)
    for (int f = 0; f < 2; ++f) {
      auto ap = f == 0 ? ap0 : ap1;
      auto u_h = Kokkos::create_mirror_view(u[f]);
      for (int j = 0; j < int(u_h.extent(1)); ++j)
        for (int i = 0; i < int(u_h.extent(0)); ++i) {
          const Real x = g.face_coord(0, i) - shape.cx, y = g.face_coord(1, j) - shape.cy;
          Real lo, hi;
          const bool raw = f == 0 ? clip(x, y, lo, hi) : clip(y, x, lo, hi);
          const int di = f == 1, dj = f == 0;  // the face's second vertex
          if (pass == 0) {
            if (raw && ap(i, j, 0) == 0) wall_vertex[size_t(i) + size_t(nvx) * j] = wall_vertex[size_t(i + di) + size_t(nvx) * (j + dj)] = 1;
            continue;
          }
          u_h(i, j, 0) = 0;
          if (!raw || ap(i, j, 0) == 0) continue;
          const Real c0 = f == 0 ? y : x;
          auto psi_end = [&](Real s, bool at_wall, int vi, int vj) {
            if (at_wall || wall_vertex[size_t(vi) + size_t(nvx) * vj]) return psi_wall;
            const Real px = f == 0 ? x : s, py = f == 0 ? s : y;
            return -omega * (px * px + py * py) / 2;
          };
          const Real p_lo = psi_end(lo, lo > c0, i, j), p_hi = psi_end(hi, hi < c0 + h, i + di, j + dj);
          // x faces: u h a = psi(hi) - psi(lo); y faces: v h a = -(psi(hi) - psi(lo)).
          u_h(i, j, 0) = (f == 0 ? 1 : -1) * (p_hi - p_lo) / (ap(i, j, 0) * h);
        }
      if (pass == 1) Kokkos::deep_copy(u[f], u_h);
    }
}

}  // namespace drum::vof
