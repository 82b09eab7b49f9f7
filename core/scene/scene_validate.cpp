// Scene validation: every value in range, the values consistent with each
// other. The bounds come from DESIGN.md / CASES.md (0 < fill < 1, mu_2 >
// mu_s so that mu(I) rises, the "stiff and extreme" envelope R <= 1.5 m and
// d_p 0.1..10 mm taken with margin) and from what the continuum model means:
// a grain must be small against the drum (d_p < R/10) and denser than air.
// Each failure is one line "KEY = VALUE: must ..." (InputError).
#include <cmath>
#include <cstdio>
#include <string>

#include "core/scene/scene.hpp"
#include "core/scene/scene_keys.hpp"
#include "core/scene/text_values.hpp"
#include "kernels/rheology/barker_gray.hpp"

namespace drum {

namespace {

constexpr int kMinCells = 8;       // below this the wall cuts every cell and the bed has no interior
constexpr int kMaxCells2 = 65536;  // keeps cell counts in int range
constexpr int kMaxCells3 = 4096;
constexpr int kMinLayers3 = 2;      // cells between the symmetry plane and the end wall (3D)
constexpr long kMaxLayers3 = 65536;

std::string show(Real x) {
  std::string s = format_real(x);
  if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
  return s;
}

[[noreturn]] void fail(const std::string& key, Real value, const std::string& allowed) {
  throw InputError(key + " = " + show(value) + ": " + allowed);
}

void require_open(const std::string& key, Real v, Real lo, Real hi) {
  if (!(v > lo && v < hi)) fail(key, v, "must be in (" + show(lo) + ", " + show(hi) + ")");
}
void require_positive(const std::string& key, Real v) {
  if (!(v > 0)) fail(key, v, "must be > 0");
}
// An integer count in [lo, hi] (closed).
void require_range(const std::string& key, int v, int lo, int hi) {
  if (v < lo || v > hi) fail(key, v, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

void check_finite(const Scene& s) {
  visit_scene_keys(s, [](const char* section, const char* key, const auto& member, Need, const char*) {
    using T = std::remove_cv_t<std::remove_reference_t<decltype(member)>>;
    if constexpr (std::is_same_v<T, Real>) {
      if (!std::isfinite(member))
        fail(std::string(section) + "." + key, member, "must be a finite number");
    }
  });
}

// The grain checks shared by [material] and [species2].
void check_grains(const std::string& sec, Real rho_p, Real d_p, Real mu_s, Real mu_2, const Scene& s) {
  if (!(rho_p > s.air.rho)) fail(sec + ".rho_p", rho_p, "must exceed air.rho = " + show(s.air.rho));
  if (!(rho_p <= 1e5)) fail(sec + ".rho_p", rho_p, "must be <= 1e5 kg/m^3");
  if (!(d_p > 0)) fail(sec + ".d_p", d_p, "must be > 0 (a diameter in m)");
  const Real d_max = s.drum.radius / 10;
  if (!(d_p < d_max))
    fail(sec + ".d_p", d_p, "must be < drum.radius/10 = " + show(d_max) + " m (many grains across the drum)");
  if (!(mu_s > 0)) fail(sec + ".mu_s", mu_s, "must be > 0");
  if (!(mu_s < 10)) fail(sec + ".mu_s", mu_s, "must be < 10");
  if (!(mu_2 > mu_s)) fail(sec + ".mu_2", mu_2, "must exceed " + sec + ".mu_s = " + show(mu_s));
  if (!(mu_2 < 10)) fail(sec + ".mu_2", mu_2, "must be < 10");
}

void check_drum(const Scene& s) {
  const auto& d = s.drum;
  if (!(d.radius > 0 && d.radius <= 10)) fail("drum.radius", d.radius, "must be in (0, 10] m");
  if (s.grid.dim == 3 && !(d.length > 0))
    fail("drum.length", d.length, "must be > 0 in 3D (the full drum length W in m)");
  if (!(d.length >= 0 && d.length <= 100)) fail("drum.length", d.length, "must be in [0, 100] m");
  require_open("drum.fill", d.fill, 0, 1);
  if (!(std::fabs(d.omega) <= 1e4)) fail("drum.omega", d.omega, "must be in [-1e4, 1e4] rad/s");
}

void check_material(const Scene& s) {
  const auto& m = s.material;
  require_positive("air.rho", s.air.rho);
  require_positive("air.eta", s.air.eta);
  check_grains("material", m.rho_p, m.d_p, m.mu_s, m.mu_2, s);
  require_positive("material.i0", m.i0);
  if (!(m.phi > 0 && m.phi <= 1)) fail("material.phi", m.phi, "must be in (0, 1]");
  if (!(m.phi * m.rho_p > s.air.rho))
    fail("material.phi", m.phi, "phi*rho_p must exceed air.rho = " + show(s.air.rho));
  if (!(m.eta_max > s.air.eta)) fail("material.eta_max", m.eta_max, "must exceed air.eta = " + show(s.air.eta));
  if (s.species2) {
    const auto& b = *s.species2;
    check_grains("species2", b.rho_p, b.d_p, b.mu_s, b.mu_2, s);
  }
}

// 3D: the half length W/2 is cut into layers of the cross-section's cell
// size h = 2R/cells (core/geometry/drum_grid.cpp rounds the same way); one
// layer would put the symmetry plane and the end wall on the same cell.
void check_layers(const Scene& s) {
  const Real layers = 0.5 * s.drum.length * s.grid.cells / (2 * s.drum.radius);
  char n[32];
  std::snprintf(n, sizeof n, "%.3g", layers);
  const std::string head = "grid.cells = " + std::to_string(s.grid.cells) + ": ";
  if (!(layers <= Real(kMaxLayers3)))
    throw InputError(head + "drum.length = " + show(s.drum.length) + " m in 3D makes " + n +
                     " cells along z, must be <= " + std::to_string(kMaxLayers3));
  if (std::lround(layers) < kMinLayers3)
    throw InputError(head + "too coarse for drum.length = " + show(s.drum.length) + " m in 3D (W/2 spans " + n +
                     " cells, must be >= " + std::to_string(kMinLayers3) + ")");
}

void check_numerics(const Scene& s) {
  const auto& g = s.grid;
  if (g.dim != 2 && g.dim != 3) fail("grid.dim", g.dim, "must be 2 or 3");
  const int max_cells = g.dim == 3 ? kMaxCells3 : kMaxCells2;
  if (g.cells < kMinCells) fail("grid.cells", g.cells, "too coarse, must be >= " + std::to_string(kMinCells));
  if (g.cells > max_cells) fail("grid.cells", g.cells, "must be <= " + std::to_string(max_cells) + " in " +
                                                           std::to_string(g.dim) + "D");
  if (g.dim == 3) check_layers(s);
  const auto& t = s.time;
  if (t.revs != 0) {
    if (!(t.revs > 0)) fail("time.revs", t.revs, "must be > 0");
    if (s.drum.omega == 0) fail("time.revs", t.revs, "needs drum.omega != 0 (give time.end for a drum at rest)");
    // The loader turns revs into end = revs 2 pi / |omega|; a tiny omega or
    // a huge revs must not make that infinite (or a tiny one make it 0).
    const Real end = t.revs * 2 * M_PI / std::fabs(s.drum.omega);
    if (!(std::isfinite(end) && end > 0))
      fail("time.revs", t.revs, "with drum.omega = " + show(s.drum.omega) + " gives time.end = " + show(end) +
                                    " s, must be finite and > 0");
  } else {
    require_positive("time.end", t.end);
  }
  if (!(t.co > 0 && t.co <= 1)) fail("time.co", t.co, "must be in (0, 1]");
  if (!(t.co_alpha >= 0 && t.co_alpha <= 1)) fail("time.co_alpha", t.co_alpha, "must be in [0, 1]");
  require_positive("time.dt_max", t.dt_max);
  require_open("solver.poisson_tol", s.solver.poisson_tol, 0, 1);
  require_open("solver.viscous_tol", s.solver.viscous_tol, 0, 1);
  if (!(s.solver.emptied_blend_alpha > 0 && s.solver.emptied_blend_alpha <= 1))
    fail("solver.emptied_blend_alpha", s.solver.emptied_blend_alpha, "must be in (0, 1]");
  require_range("solver.picard", s.solver.picard, 0, 100);
  require_range("solver.poisson_max_iterations", s.solver.poisson_max_iterations, 1, 100000);
  require_range("solver.viscous_max_cycles", s.solver.viscous_max_cycles, 1, 100000);
  require_range("solver.viscous_sweeps", s.solver.viscous_sweeps, 1, 100);
  require_range("solver.viscous_block_sweeps", s.solver.viscous_block_sweeps, 0, 100);
  require_range("solver.viscous_stiff_sweeps", s.solver.viscous_stiff_sweeps, 0, 1000);
  require_range("solver.viscous_restart", s.solver.viscous_restart, 1, 1000);
  if (!(s.solver.viscous_wall_layers >= 0 && s.solver.viscous_wall_layers <= 100))
    fail("solver.viscous_wall_layers", s.solver.viscous_wall_layers, "must be in [0, 100]");
  require_range("solver.viscous_wall_band", s.solver.viscous_wall_band, 0, 3);
  require_range("solver.viscous_coarse_direct_max", s.solver.viscous_coarse_direct_max, 0, 100000);
  require_positive("output.snapshot_interval", s.output.snapshot_interval);
  require_positive("output.checkpoint_interval", s.output.checkpoint_interval);
  require_positive("output.picture_interval", s.output.picture_interval);
}

// barker-gray regularises below the lower edge of the JFP curve's
// well-posed range; a curve without one (mu_2 - mu_s too small) has no such
// edge, so the law is undefined there rather than silently JFP.
void check_law(const Scene& s) {
  const std::string& law = s.rheology.law;
  if (law == "jfp") return;
  if (law != "barker-gray") throw InputError("rheology.law = '" + law + "': must be jfp or barker-gray");
  auto need = [&](const std::string& sec, Real mu_s, Real mu_2) {
    if (!(rheology::well_posed_lower_edge(mu_s, mu_2, s.material.i0) > 0))
      throw InputError("rheology.law = 'barker-gray': the mu(I) curve of " + sec + " (mu_s = " + show(mu_s) +
                       ", mu_2 = " + show(mu_2) + ", i0 = " + show(s.material.i0) +
                       ") is ill posed at every I (Barker et al. 2015), so it has no I_N to regularise below");
  };
  need("material", s.material.mu_s, s.material.mu_2);
  if (s.species2) need("species2", s.species2->mu_s, s.species2->mu_2);
}

void check_words(const Scene& s) {
  if (s.name.empty()) throw InputError("name = '': must not be empty");
  for (char ch : s.name) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
                    ch == '-' || ch == '_' || ch == '.';
    if (!ok) throw InputError("name = '" + s.name + "': only letters, digits, '-', '_' and '.' are allowed");
  }
  if (s.description.find_first_of("\r\n") != std::string::npos)
    throw InputError("description: must be one line (`drum_kokkos scenes` prints one line per scene)");
  if (s.init.motion != "rest" && s.init.motion != "solid-body")
    throw InputError("init.motion = '" + s.init.motion + "': must be rest or solid-body");
  const std::string& ep = s.solver.emptied_pressure;
  if (ep != "keep" && ep != "reset" && ep != "air" && ep != "scale" && ep != "blend")
    throw InputError("solver.emptied_pressure = '" + ep + "': must be keep, reset, air, scale or blend");
}

}  // namespace

void validate_scene(const Scene& s) {
  check_finite(s);
  check_words(s);
  check_drum(s);
  check_material(s);
  check_numerics(s);
  check_law(s);
}

}  // namespace drum
