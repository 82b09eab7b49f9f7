// Analytic face masks and wall distances of the viscous solve (viscous_walls.hpp).
#include "core/viscous/viscous_walls.hpp"

#include <stdexcept>

#include "core/par_for.hpp"

namespace drum::viscous {

namespace {

// Plain copy of the domain for kernels.
struct DomainSpec {
  int dim;
  int drum;
  Real R, cx, cy;
  int side[3][2];
  Real hi[3];  // upper boundary plane per axis, global index units of the level
};

DomainSpec make_spec(const Grid& g, const ViscousDomain& dom, const Real3& hi) {
  DomainSpec s;
  s.dim = g.dim;
  s.drum = dom.drum ? 1 : 0;
  s.R = dom.radius; s.cx = dom.cx; s.cy = dom.cy;
  for (int a = 0; a < 3; ++a) {
    s.hi[a] = hi[a];
    for (int b = 0; b < 2; ++b) s.side[a][b] = int(dom.side[a][b]);
  }
  return s;
}

KOKKOS_INLINE_FUNCTION Real coord(const Grid& g, int a, int i, bool face) {
  return face ? g.face_coord(a, i) : g.cell_centre(a, i);
}

}  // namespace

ViscousDomain drum_domain(Real radius, Real omega, Real cx, Real cy) {
  ViscousDomain d;
  d.drum = true;
  d.radius = radius; d.omega = omega; d.cx = cx; d.cy = cy;
  return d;
}

void check_domain(const ViscousDomain& dom, const Decomposition& dec) {
  const Grid& g = dec.global_grid();
  if (dom.drum && !(dom.radius > 0)) throw std::invalid_argument("viscous: drum radius must be > 0");
  for (int a = 0; a < g.dim; ++a) {
    const bool per = dom.side[a][0] == Side::periodic || dom.side[a][1] == Side::periodic;
    if (per != (dec.periodic()[a] != 0))
      throw std::invalid_argument("viscous: periodic sides of axis " + std::to_string(a) +
                                  " must match the decomposition");
    if (per && (dom.side[a][0] != dom.side[a][1]))
      throw std::invalid_argument("viscous: a periodic axis must be periodic on both sides");
    if (per && g.n_global[a] % 2 != 0)
      throw std::invalid_argument("viscous: periodic axis " + std::to_string(a) + " needs an even cell count");
  }
}

void build_walls(const Grid& g, const ViscousDomain& dom, ViscousCoef& c) {
  Real3 hi;
  for (int a = 0; a < 3; ++a) hi[a] = Real(g.n_global[a]);
  build_walls(g, dom, c, hi);
}

void build_walls(const Grid& g, const ViscousDomain& dom, ViscousCoef& c, const Real3& hi) {
  const DomainSpec s = make_spec(g, dom, hi);
  c.dim = g.dim;
  c.h = g.h;
  c.walls.g = g;
  c.walls.drum = s.drum;
  c.walls.R = s.R; c.walls.cx = s.cx; c.walls.cy = s.cy;
  for (int a = 0; a < 3; ++a) {
    c.walls.hi[a] = s.hi[a];
    for (int b = 0; b < 2; ++b) c.walls.side[a][b] = s.side[a][b];
  }
  for (int f = 0; f < g.dim; ++f) {
    c.act[f] = IntField("viscous::act", g.face_extent(f, 0), g.face_extent(f, 1), g.face_extent(f, 2));
    const IntField act = c.act[f];
    par_for("viscous::build_walls", g.all_faces(f), KOKKOS_LAMBDA(const int i, const int j, const int k) {
      const int idx[3] = {i, j, k};
      Real x[3];
      bool inside = true;
      for (int a = 0; a < 3; ++a) {
        x[a] = coord(g, a, idx[a], a == f);
        const int gi = g.global_index(a, idx[a]);
        // strictly inside: the face centre below the upper plane (gi + 1/2 across it)
        const Real xa = index_centre(a, f, gi);
        if (a < s.dim && s.side[a][0] != 0) inside = inside && (a == f ? gi > 0 : gi >= 0) && xa < s.hi[a];
      }
      const Real dx = x[0] - s.cx, dy = x[1] - s.cy;
      if (s.drum) inside = inside && (dx * dx + dy * dy < s.R * s.R);
      act(i, j, k) = inside ? 1 : 0;
    });
  }
  c.open_c = IntField("viscous::open_c", g.extent(0), g.extent(1), g.extent(2));
  const IntField open = c.open_c;
  par_for("viscous::open_cells", g.all_cells(), KOKKOS_LAMBDA(const int i, const int j, const int k) {
    const int idx[3] = {i, j, k};
    bool inside = true;
    for (int a = 0; a < s.dim; ++a) {
      const int gi = g.global_index(a, idx[a]);
      if (s.side[a][0] != 0) inside = inside && gi >= 0 && Real(gi) < s.hi[a];  // any part below the plane
    }
    if (s.drum) {
      const Real dx = kmath::max(kmath::fabs(g.cell_centre(0, i) - s.cx) - g.h / 2, Real(0));
      const Real dy = kmath::max(kmath::fabs(g.cell_centre(1, j) - s.cy) - g.h / 2, Real(0));
      inside = inside && dx * dx + dy * dy < s.R * s.R;
    }
    open(i, j, k) = inside ? 1 : 0;
  });
}

void rigid_motion(const Grid& g, const ViscousDomain& dom, const FaceField& u) {
  const Real om = dom.omega, cx = dom.cx, cy = dom.cy;
  for (int f = 0; f < g.dim; ++f) {
    const ScalarField uf = u[f];
    par_for("viscous::rigid_motion", g.all_faces(f), KOKKOS_LAMBDA(const int i, const int j, const int k) {
      const Real x = (f == 0 ? g.face_coord(0, i) : g.cell_centre(0, i)) - cx;
      const Real y = (f == 1 ? g.face_coord(1, j) : g.cell_centre(1, j)) - cy;
      uf(i, j, k) = f == 0 ? -om * y : (f == 1 ? om * x : Real(0));
    });
  }
}

}  // namespace drum::viscous
