// Drum figures on synthetic fields whose answer is known exactly
// (docs/diagnostics.md): tilted plane beds, an S-shaped surface, a shear
// layer on rigid rotation, a detached blob, a centrifuged ring.
#include <catch2/catch.hpp>
#include <mpi.h>

#include <cmath>

#include "core/diagnostics/drum_diagnostics.hpp"
#include "core/initial_state.hpp"
#include "tests/diagnostics/diagnostics_test_util.hpp"

using namespace drum;
using namespace drum::test;

namespace {

struct Bed {
  Real theta, d;  // angle [deg], signed distance of the plane from the axis along n_up
};

DrumFigures plane_figures(DrumSetup& s, const Scene& sc, Bed bed) {
  const Real th = bed.theta * M_PI / 180;
  set_alpha(s, plane_bed(s.shape, bed.theta, -bed.d * std::sin(th), bed.d * std::cos(th)));
  const DrumDiagnostics diag(s, sc);
  return diag.compute(s.state, 0);
}

}  // namespace

// The column heights are exact for a plane cut by exact fractions, so the
// fit is exact up to round-off: sums of ~30 terms of size R/h = 32 give
// ~1e-13 relative, we allow 1e-9 degrees and 1e-9 R.
TEST_CASE("diagnostics: a tilted plane bed gives its angle, chord and no S-shape", "[diagnostics][unit]") {
  const Scene sc = diag_scene(2, 64);
  DrumSetup s = make_drum_setup(sc, MPI_COMM_SELF);
  const Real R = s.shape.radius;
  for (const Bed bed : {Bed{30, fill_level(R, 0.314)}, Bed{-20, fill_level(R, 0.4)}, Bed{45, fill_level(R, 0.25)},
                        Bed{0.0, fill_level(R, 0.5)}, Bed{30, fill_level(R, 0.6)}}) {
    const DrumFigures f = plane_figures(s, sc, bed);
    const Real th = bed.theta * M_PI / 180;
    INFO("theta " << bed.theta << " d/R " << bed.d / R << " points " << f.surface.points);
    REQUIRE(f.surface.valid);
    CHECK(std::fabs(f.angle_deg - bed.theta) < 1e-9);
    CHECK(std::fabs(f.surface.mid_x - (-bed.d * std::sin(th))) < 1e-9 * R);
    CHECK(std::fabs(f.surface.mid_y - bed.d * std::cos(th)) < 1e-9 * R);
    CHECK(std::fabs(f.surface.chord - 2 * std::sqrt(R * R - bed.d * bed.d)) < 1e-9 * R);
    CHECK(std::fabs(f.s_shape) < 1e-10);
    CHECK(f.surface.points >= 12);
    CHECK(f.airborne_fraction == 0);
  }
}

// S-shaped surface: straight over the middle half of the chord and two
// cells beyond (so the fit is exact up to the 400-piece quadrature of the
// cell fractions, ~1e-5 of a cell), bumps of height A on either end with
// the cascading sign (lower end above the line, upper end below):
// s_shape = A / L by definition. The sampled maximum of sin^2 misses the
// peak by at most half a column along s, a relative error
// (pi (ds/2) / w)^2 ~ 2% at 64 cells (w ~ 12 cells, the bump's width); the
// column means add ~0.5%: tolerance 3%.
TEST_CASE("diagnostics: an S-shaped surface gives the s_shape it was built with", "[diagnostics][unit]") {
  const Scene sc = diag_scene(2, 64);
  DrumSetup s = make_drum_setup(sc, MPI_COMM_SELF);
  const Real R = s.shape.radius, d = fill_level(R, 0.35), th = 30 * M_PI / 180;
  const Real tx = std::cos(th), ty = std::sin(th), mx = -d * ty, my = d * tx;
  const Real L = 2 * std::sqrt(R * R - d * d);
  for (const Real A : {0.05 * L, 0.02 * L}) {
    const Real s0 = L / 4 + 2 * s.global.h, w = L / 2 - s0;  // bumps clear of the fit window
    auto dev = [=](Real sc_) {
      const Real a = std::fabs(sc_);
      if (a < s0 || a > L / 2) return Real(0);
      const Real q = std::sin(M_PI * (a - s0) / w);
      return -std::copysign(A * q * q, sc_);
    };
    auto surface = [=](Real x) {  // solve x = mx + s tx - dev(s) ty for s (contraction 0.36), return y
      Real sv = (x - mx) / tx;
      for (int it = 0; it < 40; ++it) sv = (x - mx + dev(sv) * ty) / tx;
      return my + sv * ty + dev(sv) * tx;
    };
    const Real cx = s.shape.cx, cy = s.shape.cy;
    set_alpha(s, [&](Real x0, Real x1, Real y0, Real y1, Real) {
      return square_below_curve([&](Real x) { return cy + surface(x - cx); }, x0, x1, y0, y1);
    });
    const DrumFigures f = DrumDiagnostics(s, sc).compute(s.state, 0);
    INFO("A/L " << A / L << " s_shape " << f.s_shape << " angle " << f.angle_deg);
    REQUIRE(f.surface.valid);
    CHECK(std::fabs(f.angle_deg - 30) < 1e-6);
    CHECK(std::fabs(f.s_shape - A / L) < 0.03 * A / L);
  }
}

// u = Omega x r + U0 (1 - zeta / delta) e_s (zeta = depth below the plane,
// e_s downhill) is linear in x and y, so the bilinear samples are exact and
// both layer depths come out to round-off: the lab-frame zero at
// zeta* = (U0 + Omega zeta_c) / (Omega + U0 / delta) (zeta_c = -|OM|, the
// axis above the chord's midpoint) and the 10% fall of u - Omega x r at
// 0.9 delta.
TEST_CASE("diagnostics: a shear layer on rigid rotation gives its depth", "[diagnostics][unit]") {
  const Scene sc = diag_scene(2, 64);
  DrumSetup s = make_drum_setup(sc, MPI_COMM_SELF);
  const Real R = s.shape.radius, d = fill_level(R, 0.314), th = 30 * M_PI / 180, W = sc.drum.omega;
  const Real tx = std::cos(th), ty = std::sin(th), cx = s.shape.cx, cy = s.shape.cy;
  const Real U0 = 0.5, delta = 0.02;
  set_alpha(s, plane_bed(s.shape, 30, -d * ty, d * tx));
  set_velocity(s, [=](Real x, Real y, Real, int comp) {
    const Real zeta = -(-(x - cx) * ty + (y - cy) * tx - d);  // depth below the plane
    const Real U = U0 * (1 - zeta / delta);
    return comp == 0 ? -W * (y - cy) - U * tx : W * (x - cx) - U * ty;
  });
  const DrumFigures f = DrumDiagnostics(s, sc).compute(s.state, 0);
  REQUIRE(f.surface.valid);
  const Real zeta_c = d;  // d < 0: the axis lies |d| above the midpoint
  const Real expect = (U0 + W * zeta_c) / (W + U0 / delta);
  INFO("lab " << f.flowing_layer_depth_lab << " expect " << expect << " rel " << f.flowing_layer_depth_rel);
  CHECK(std::fabs(f.flowing_layer_depth_lab - expect) < 1e-9 * R);
  CHECK(std::fabs(f.flowing_layer_depth_rel - 0.9 * delta) < 1e-9 * R);
  CHECK(f.flowing_layer_depth == f.flowing_layer_depth_lab);  // midpoint below the axis
  // Surface profile one cell below the line, perpendicular to the radius
  // through the midpoint: rigid rotation adds -Omega (h + |d|) everywhere.
  const Real h = s.global.h;
  CHECK(std::fabs(f.surface_velocity_max - (U0 * (1 - h / delta) - W * (h - d))) < 1e-12);
  // Depth profile: u_minus_rigid is exactly U(zeta) at every valid sample.
  Real err = 0;
  int n = 0;
  for (const ProfilePoint& p : f.depth_profile)
    if (p.valid) {
      err = std::max(err, std::fabs(p.u_minus_rigid - U0 * (1 - p.coord / delta)));
      ++n;
    }
  CHECK(n > 40);
  CHECK(err < 1e-12);
}

// A bed plus a disc of grains in the air above it: the airborne volume is
// the disc's (the same alpha summed separately, to round-off), and close to
// pi r^2 (area sampled on 32 x 32 points per cell: < 1%).
TEST_CASE("diagnostics: the airborne fraction of a bed plus a detached blob is the blob", "[diagnostics][unit]") {
  const Scene sc = diag_scene(2, 64);
  DrumSetup s = make_drum_setup(sc, MPI_COMM_SELF);
  const Real R = s.shape.radius, d = fill_level(R, 0.314), r = 0.12 * R;
  const Real bx = s.shape.cx + 0.2 * R, by = s.shape.cy + 0.45 * R;
  auto blob = [=](Real x0, Real x1, Real y0, Real y1) {
    int in = 0;
    for (int a = 0; a < 32; ++a)
      for (int b = 0; b < 32; ++b) {
        const Real x = x0 + (a + 0.5) * (x1 - x0) / 32, y = y0 + (b + 0.5) * (y1 - y0) / 32;
        in += (x - bx) * (x - bx) + (y - by) * (y - by) < r * r;
      }
    return Real(in) / 1024;
  };
  const auto bed = plane_bed(s.shape, 25, -d * std::sin(25 * M_PI / 180), d * std::cos(25 * M_PI / 180));
  Real blob_volume = 0;
  set_alpha(s, [&](Real x0, Real x1, Real y0, Real y1, Real z) {
    const Real b = blob(x0, x1, y0, y1);
    blob_volume += b * (x1 - x0) * (y1 - y0);  // the blob lies in full cells
    return std::max(bed(x0, x1, y0, y1, z), b);
  });
  const DrumFigures f = DrumDiagnostics(s, sc).compute(s.state, 0);
  const Real airborne = f.airborne_fraction * f.granular_volume;
  INFO("airborne " << airborne << " blob " << blob_volume << " pi r^2 " << M_PI * r * r);
  CHECK(std::fabs(airborne - blob_volume) < 1e-12 * blob_volume);
  CHECK(std::fabs(blob_volume - M_PI * r * r) < 0.01 * M_PI * r * r);
  REQUIRE(f.surface.valid);
  CHECK(std::fabs(f.angle_deg - 25) < 1e-9);  // blob columns are double-valued: left out of the fit
}

// A ring of grains on the wall (centrifuging) covers the whole wall and has
// nothing airborne; a flat bed at rest with f = 1/2 covers half the wall
// (within the cut cells' discretisation, one cell of arc at either end).
TEST_CASE("diagnostics: wall coverage of a centrifuged ring and of a half-full drum", "[diagnostics][unit]") {
  const Scene sc = diag_scene(2, 64, 16.4, 0.36);
  DrumSetup s = make_drum_setup(sc, MPI_COMM_SELF);
  const Real R = s.shape.radius, cx = s.shape.cx, cy = s.shape.cy;
  set_alpha(s, [&](Real x0, Real x1, Real y0, Real y1, Real) {
    int in = 0;
    for (int a = 0; a < 16; ++a)
      for (int b = 0; b < 16; ++b) {
        const Real x = x0 + (a + 0.5) * (x1 - x0) / 16 - cx, y = y0 + (b + 0.5) * (y1 - y0) / 16 - cy;
        in += x * x + y * y > 0.64 * R * R;
      }
    return Real(in) / 256;
  });
  const DrumDiagnostics diag(s, sc);
  DrumFigures f = diag.compute(s.state, 0);
  CHECK(f.wall_coverage == 1.0);
  CHECK(f.airborne_fraction == 0);
  set_alpha(s, plane_bed(s.shape, 0, 0, 0));
  f = diag.compute(s.state, 0);
  INFO("coverage " << f.wall_coverage);
  CHECK(std::fabs(f.wall_coverage - 0.5) < 2 * s.global.h / (M_PI * R));
}

// Mass and kinetic energy. The flat bed of init_flat_bed holds rho_gp f pi
// R^2 to round-off. A drum full of grains in rigid rotation has KE =
// rho_gp Omega^2 pi R^4 / 4; the face-averaged |u|^2 and the cut cells
// make it second order: the error falls by >= 3x from 32 to 64 cells and
// is < 1% at 64.
TEST_CASE("diagnostics: granular mass and kinetic energy of rigid rotation", "[diagnostics][unit]") {
  Real err[2];
  for (int n : {32, 64}) {
    const Scene sc = diag_scene(2, n);
    DrumSetup s = make_drum_setup(sc, MPI_COMM_SELF);
    const Real R = s.shape.radius, W = sc.drum.omega, rho = sc.material.phi * sc.material.rho_p;
    const DrumDiagnostics diag(s, sc);
    DrumFigures f = diag.compute(s.state, 0);
    CHECK(std::fabs(f.granular_mass - rho * 0.314 * M_PI * R * R) < 1e-12 * f.granular_mass);
    CHECK(f.kinetic_energy == 0);
    set_alpha(s, [](Real, Real, Real, Real, Real) { return Real(1); });
    const Real cx = s.shape.cx, cy = s.shape.cy;
    set_velocity(s, [=](Real x, Real y, Real, int c) { return c == 0 ? -W * (y - cy) : W * (x - cx); });
    f = diag.compute(s.state, 0);
    const Real ke = rho * W * W * M_PI * std::pow(R, 4) / 4;
    err[n == 64] = std::fabs(f.kinetic_energy - ke) / ke;
  }
  INFO("KE relative errors " << err[0] << " " << err[1]);
  CHECK(err[1] < 0.01);
  CHECK(err[0] > 3 * err[1]);
}

// 3D half drum: a z-uniform plane bed gives the angle on the symmetry plane
// and on the end wall; a z-uniform velocity gives an end-wall ratio of 1.
TEST_CASE("diagnostics: 3D symmetry-plane and end-wall angles and the axial profile", "[diagnostics][unit]") {
  const Scene sc = diag_scene(3, 32, 1.45, 0.314, 0.0975);
  DrumSetup s = make_drum_setup(sc, MPI_COMM_SELF);
  const Real R = s.shape.radius, d = fill_level(R, 0.314), th = 30 * M_PI / 180;
  set_alpha(s, plane_bed(s.shape, 30, -d * std::sin(th), d * std::cos(th)));
  const Real W = sc.drum.omega, cx = s.shape.cx, cy = s.shape.cy;
  set_velocity(s, [=](Real x, Real y, Real, int c) {
    return c == 0 ? -W * (y - cy) - 0.3 : (c == 1 ? W * (x - cx) - 0.3 * std::tan(th) : 0.0);
  });
  const DrumFigures f = DrumDiagnostics(s, sc).compute(s.state, 0);
  REQUIRE(f.surface.valid);
  REQUIRE(f.surface_endwall.valid);
  CHECK(std::fabs(f.angle_deg - 30) < 1e-9);
  CHECK(std::fabs(f.angle_endwall_deg - 30) < 1e-9);
  CHECK(int(f.axial_profile.size()) == s.global.n_global[2]);
  CHECK(std::fabs(f.endwall_velocity_ratio - 1) < 1e-12);
}
