// Pointwise disc geometry (core/geometry/circle_geometry.hpp) against
// independent references: the textbook G(x) primitive in long double, the
// cap formula, brute-force bisection; mirror images bitwise.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "core/geometry/circle_geometry.hpp"

using namespace drum;
using namespace drum::geom;

namespace {

using LD = long double;

// Reference: |[x0,x1]x[y0,y1] ∩ disc| from G(x) = (x s + R^2 asin(x/R))/2 with
// the chord's breakpoints, in long double (an independent formula).
LD ref_G(LD x, LD R) {
  x = std::max(-R, std::min(R, x));
  return 0.5L * (x * std::sqrt(R * R - x * x) + R * R * std::asin(x / R));
}

LD ref_area(LD x0, LD x1, LD y0, LD y1, LD R) {
  LD bp[8];
  int n = 0;
  bp[n++] = x0;
  bp[n++] = x1;
  const LD cand[6] = {-R, R, std::sqrt(std::max(LD(0), R * R - y0 * y0)), -std::sqrt(std::max(LD(0), R * R - y0 * y0)),
                      std::sqrt(std::max(LD(0), R * R - y1 * y1)), -std::sqrt(std::max(LD(0), R * R - y1 * y1))};
  for (LD c : cand)
    if (c > x0 && c < x1) bp[n++] = c;
  std::sort(bp, bp + n);
  LD area = 0;
  for (int q = 0; q + 1 < n; ++q) {
    const LD a = bp[q], b = bp[q + 1], m = 0.5L * (a + b);
    if (b <= a || std::fabs(m) >= R) continue;
    const LD s = std::sqrt(R * R - m * m);
    if (y1 <= -s || y0 >= s) continue;
    const LD G = ref_G(b, R) - ref_G(a, R);
    const LD up = y1 < s ? y1 * (b - a) : G;
    const LD lo = y0 > -s ? y0 * (b - a) : -G;
    area += up - lo;
  }
  return area;
}

}  // namespace

TEST_CASE("theta - sin(theta): series and direct branch agree with long double", "[geometry][unit]") {
  for (double t = 0.05; t < 3.1; t += 0.0137) {
    const LD ref = LD(t) - std::sin(LD(t));
    // The series is accurate to a few roundings; the direct branch (t >= 1)
    // loses up to 6/t^2 of them (t - sin t at t = 1 is 0.16 t).
    REQUIRE(std::fabs(theta_minus_sin(t) - double(ref)) <= 8e-16 * double(ref));
  }
  REQUIRE(theta_minus_sin(0.0) == 0.0);
  const double t = 1e-4;  // pure series: t^3/6 (1 - t^2/20) to far below eps
  REQUIRE(theta_minus_sin(t) == Approx(t * t * t / 6 * (1 - t * t / 20)).epsilon(1e-15));
}

TEST_CASE("rectangle ∩ disc area matches the long-double G(x) reference", "[geometry][unit]") {
  std::mt19937_64 rng(20240602);
  std::uniform_real_distribution<double> pos(-1.3, 1.3), size(1e-3, 0.6);
  const double R = 1.0;
  for (int n = 0; n < 20000; ++n) {
    const double x0 = pos(rng), y0 = pos(rng), x1 = x0 + size(rng), y1 = y0 + size(rng);
    const double a = rect_area(R, x0, x1, y0, y1);
    const LD ref = ref_area(x0, x1, y0, y1, R);
    // Both exact up to their input precision: eps R (x1 - x0) absolute.
    REQUIRE(std::fabs(a - double(ref)) <= 4e-16 * (x1 - x0 + y1 - y0));
    REQUIRE(a >= 0.0);
    REQUIRE(a <= (x1 - x0) * (y1 - y0) * (1 + 1e-15));
  }
  REQUIRE(rect_area(R, -R, R, -R, R) == Approx(M_PI).epsilon(1e-15));
  REQUIRE(rect_area(R, -2, 2, -3, 0) == Approx(M_PI / 2).epsilon(1e-15));
  REQUIRE(rect_area(R, 1.0, 2.0, -1, 1) == 0.0);
  REQUIRE(rect_area(R, -0.5, 0.5, -0.5, 0.5) == 1.0);  // inside: exactly full
}

TEST_CASE("a thin sliver near the wall keeps its relative accuracy", "[geometry][unit]") {
  // Cap x > a of a disc of radius 100 (in units of h): R^2/2 (theta - sin theta),
  // theta = 2 acos(a/R); the naive G(x) differences would lose ~R^2/area digits.
  const double R = 100.0;
  for (double w : {1e-2, 1e-3, 1e-4, 1e-5}) {
    const double a = R - w;
    const LD th = 2 * std::acos(LD(a) / LD(R));
    const LD cap = 0.5L * LD(R) * LD(R) * (th - std::sin(th));  // long double: ~1e-19 * 6/th^2 relative
    const double area = rect_area(R, a, R + 1, -2, 2);  // holds the whole cap (half chord < 1.5)
    const double rel_ref = 1e-19 * 6 / double(th * th) + 1e-15;
    // The input a itself carries eps R: the area's condition number is 1.5 R / w.
    REQUIRE(std::fabs(area - double(cap)) <= (rel_ref + 3e-16 * 1.5 * R / w) * double(cap));
  }
}

TEST_CASE("rect area and wall normal are bitwise mirror symmetric", "[geometry][unit]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(-9, 9), size(0.01, 2);
  const double R = 8.5;
  for (int n = 0; n < 20000; ++n) {
    const double x0 = pos(rng), y0 = pos(rng), x1 = x0 + size(rng), y1 = y0 + size(rng);
    const double a = rect_area(R, x0, x1, y0, y1);
    REQUIRE(rect_area(R, -x1, -x0, y0, y1) == a);
    REQUIRE(rect_area(R, x0, x1, -y1, -y0) == a);
    REQUIRE(rect_area(R, -x1, -x0, -y1, -y0) == a);
    const Real2 w = rect_wall_normal(R, x0, x1, y0, y1);
    const Real2 wx = rect_wall_normal(R, -x1, -x0, y0, y1), wy = rect_wall_normal(R, x0, x1, -y1, -y0);
    REQUIRE(wx[0] == -w[0]);
    REQUIRE(wx[1] == w[1]);
    REQUIRE(wy[0] == w[0]);
    REQUIRE(wy[1] == -w[1]);
    REQUIRE(segment_length(R, -x0, -y1, -y0) == segment_length(R, x0, y0, y1));
  }
}

TEST_CASE("wall normal closes the rectangle with the segment lengths", "[geometry][unit]") {
  // ∮ n ds = 0 over rect ∩ disc: edge lengths inside the disc plus the arc.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> pos(-1.2, 1.2), size(0.01, 1.5);
  const double R = 1.0;
  for (int n = 0; n < 20000; ++n) {
    const double x0 = pos(rng), y0 = pos(rng), x1 = x0 + size(rng), y1 = y0 + size(rng);
    const Real2 w = rect_wall_normal(R, x0, x1, y0, y1);
    const double cx = segment_length(R, x1, y0, y1) - segment_length(R, x0, y0, y1) + w[0];
    const double cy = segment_length(R, y1, x0, x1) - segment_length(R, y0, x0, x1) + w[1];
    REQUIRE(std::fabs(cx) <= 1e-15);
    REQUIRE(std::fabs(cy) <= 1e-15);
  }
  // The whole circle: the arc's ∫ n ds vanishes; a half disc's is (0, -2R).
  const Real2 full = rect_wall_normal(R, -2, 2, -2, 2), half = rect_wall_normal(R, -2, 2, -2, 0);
  REQUIRE(std::fabs(full[0]) + std::fabs(full[1]) <= 1e-15);
  REQUIRE(half[0] == 0.0);
  REQUIRE(half[1] == Approx(-2.0).epsilon(1e-15));
}

TEST_CASE("distance along grid lines to the circle matches bisection", "[geometry][unit]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> pos(-6.2, 6.2);
  const double R = 6.0;
  const double dir[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
  int inside = 0;
  for (int n = 0; n < 5000; ++n) {
    const double px = pos(rng), py = pos(rng);
    for (int d = 0; d < 4; ++d) {
      const double got = wall_distance(R, px, py, d, 1.0);
      if (px * px + py * py >= R * R) {
        REQUIRE(got == 0.0);
        continue;
      }
      ++inside;
      // Bisection in long double on |p + t e_d| >= R for t in [0, 1]: near a
      // tangent the exit point is ill-conditioned (R / s), so the reference
      // must be more precise than the double under test.
      LD lo = 0, hi = 1;
      auto out = [&](LD t) { return std::hypot(LD(px) + t * dir[d][0], LD(py) + t * dir[d][1]) >= LD(R); };
      if (!out(hi)) {
        REQUIRE(got == 1.0);
        continue;
      }
      for (int it = 0; it < 200; ++it) (out(0.5L * (lo + hi)) ? hi : lo) = 0.5L * (lo + hi);
      // s has ~2 roundings, s +- px one more on |s| + |px| <= 2 R.
      REQUIRE(std::fabs(got - double(lo)) <= 4 * 2.2e-16 * (R + 1));
    }
  }
  REQUIRE(inside > 10000);
}

TEST_CASE("segment ends and lengths are exact on simple cases", "[geometry][unit]") {
  double lo = 0, hi = 0;
  REQUIRE(segment_ends(5.0, 3.0, -10, 10, lo, hi));
  REQUIRE(lo == -4.0);
  REQUIRE(hi == 4.0);
  REQUIRE(segment_length(5.0, 3.0, 0, 10) == 4.0);
  REQUIRE(segment_length(5.0, 5.0, -1, 1) == 0.0);
  REQUIRE_FALSE(segment_ends(5.0, 6.0, -1, 1, lo, hi));
  REQUIRE(disc_area_below(2.0, 0.0) == Approx(2 * M_PI).epsilon(1e-15));
  REQUIRE(disc_area_below(2.0, -3.0) == 0.0);
}
