#include "core/converge/drum_case_util.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/kokkos_compat.hpp"
#include "core/par_for.hpp"

namespace drum::converge {

namespace {

// CASES.md santos row, 2D section; everything else from the Scene defaults.
constexpr const char* kSantosSection = R"(
name = "santos-section"
description = "2D section of the santos drum for the time-step verification cases"
[drum]
radius = 0.0975
omega = 1.45
fill = 0.5
[material]
rho_p = 2460
d_p = 1.09e-3
mu_s = 0.39
mu_2 = 0.55
[grid]
dim = 2
cells = 32
[time]
end = 1.0
)";

// 1 where face (i, j) of family f is counted, else 0.
struct FaceMask {
  Grid g;
  ScalarField ap;
  Real cx, cy, r_max;  // r_max: radius of the disc of counted centres
  bool by_centre;
  int f;
  KOKKOS_INLINE_FUNCTION Real operator()(int i, int j, int k) const {
    if (by_centre) {
      const Real x = (f == 0 ? g.face_coord(0, i) : g.cell_centre(0, i)) - cx;
      const Real y = (f == 1 ? g.face_coord(1, j) : g.cell_centre(1, j)) - cy;
      return x * x + y * y < r_max * r_max ? Real(1) : Real(0);
    }
    return ap(i, j, k) > 0 ? Real(1) : Real(0);
  }
};

// The masked error m (u - ref) of one face family (ref = 0 when absent).
struct FaceErr {
  FaceMask m;
  ScalarField u, ref;
  bool has_ref;
  KOKKOS_INLINE_FUNCTION Real operator()(int i, int j, int k) const {
    const Real mk = m(i, j, k);
    return mk > 0 ? u(i, j, k) - (has_ref ? ref(i, j, k) : Real(0)) : Real(0);
  }
};

}  // namespace

std::string format_real(double x) { return fmt::format("{:.17g}", x); }

Scene santos_section(int n, const std::vector<SceneOverride>& overrides) {
  std::vector<SceneOverride> o = {{"grid.cells", std::to_string(n)}};
  o.insert(o.end(), overrides.begin(), overrides.end());
  return load_scene_text(kSantosSection, "converge santos section", "santos-section", o);
}

FaceNorms face_error(const DrumSetup& s, const FaceField& u, const FaceField& ref, FaceSet set) {
  const Grid g = s.local();
  const Real w = g.cell_volume() / (M_PI * s.shape.radius * s.shape.radius);
  FaceNorms out;
  double l2 = 0, emax = 0;
  for (int f = 0; f < g.dim; ++f) {
    const Real r_max = s.shape.radius - (set == FaceSet::core ? 3 * g.h : Real(0));
    const FaceMask m{g, s.geom.aperture[f], s.shape.cx, s.shape.cy, r_max, set != FaceSet::open, f};
    const bool has_ref = ref[f].size() > 0;
    const FaceErr err{m, u[f], has_ref ? ref[f] : u[f], has_ref};
    // Sums over the lower faces of the interior cells: every face once over
    // the ranks (the upper box faces lie outside the drum).
    const Range3 own = g.cells();
    out.l1 += par_sum("converge::face_l1", own, KOKKOS_LAMBDA(int i, int j, int k) {
      return kmath::fabs(err(i, j, k)) * w;
    });
    l2 += par_sum("converge::face_l2", own, KOKKOS_LAMBDA(int i, int j, int k) {
      const Real e = err(i, j, k);
      return e * e * w;
    });
    out.faces += long(par_sum("converge::face_count", own, KOKKOS_LAMBDA(int i, int j, int k) { return m(i, j, k); }) + 0.5);
    Real mf = 0;
    par_reduce("converge::face_max", g.faces(f), KOKKOS_LAMBDA(int i, int j, int k, Real& acc) {
      const Real e = kmath::fabs(err(i, j, k));
      if (e > acc) acc = e;
    }, Kokkos::Max<Real>(mf));
    emax = std::max(emax, double(mf));
  }
  out.l1 = s.dec->sum(out.l1);
  out.l2 = std::sqrt(s.dec->sum(l2));
  out.max = s.dec->max(emax);
  out.faces = s.dec->sum(out.faces);
  return out;
}

FaceField open_face_means(const DrumSetup& s, const std::function<double(double, double, int)>& v,
                          const std::string& label) {
  const Grid& g = s.local();
  const double R = s.shape.radius, h = g.h;
  const double gx[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
  const double gw[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
  FaceField out(g, label);
  for (int f = 0; f < g.dim; ++f) {
    auto out_h = Kokkos::create_mirror_view(out[f]);
    for (int j = 0; j < g.face_extent(f, 1); ++j)
      for (int i = 0; i < g.face_extent(f, 0); ++i) {
        // Fixed coordinate c of the face and its extent [t0, t0 + h] along the other axis.
        const double c = f == 0 ? g.face_coord(0, i) - s.shape.cx : g.face_coord(1, j) - s.shape.cy;
        const double t0 = f == 0 ? g.face_coord(1, j) - s.shape.cy : g.face_coord(0, i) - s.shape.cx;
        const double half = std::fabs(c) < R ? std::sqrt(R * R - c * c) : 0.0;
        double lo = std::max(t0, -half), hi = std::min(t0 + h, half);
        if (!(hi > lo)) lo = hi = t0 + 0.5 * h;  // closed face: the centre
        double m = 0;
        for (int q = 0; q < 4; ++q) {
          const double t = 0.5 * (lo + hi) + 0.5 * (hi - lo) * gx[q];
          m += 0.5 * gw[q] * (f == 0 ? v(c, t, f) : v(t, c, f));
        }
        out_h(i, j, 0) = m;
      }
    Kokkos::deep_copy(out[f], out_h);
  }
  return out;
}

void fill_with_air(DrumSetup& s) {
  Kokkos::deep_copy(s.state.alpha, Real(0));
  if (s.state.c.size() > 0) Kokkos::deep_copy(s.state.c, Real(0));
}

}  // namespace drum::converge
