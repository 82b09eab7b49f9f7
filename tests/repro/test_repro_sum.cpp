// repro::sums (core/repro_sum.hpp): the same bits on 1, 2 and 4 ranks, on
// every block split and for any order of the terms, on adversarial data
// (mixed signs, magnitudes 1e-20..1e20, exact cancellations), and within
// its stated precision n 2^-90 max|t| of the exact sum (Shewchuk's exact
// partials as the reference).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

#include "core/decomposition.hpp"
#include "core/repro_sum.hpp"

using namespace drum;

namespace {

std::uint64_t mix(std::uint64_t x) {  // splitmix64
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Term number l: sign and magnitude 10^(-20..20) from a hash; every 7th
// term cancels the one before it exactly.
Real term(long l) {
  if (l % 7 == 6) return -term(l - 1);
  const std::uint64_t h = mix(std::uint64_t(l));
  const Real u = Real(h >> 11) * 0x1.0p-53;
  return ((h & 1) ? -1 : 1) * std::pow(10.0, -20 + 40 * u);
}

// Shewchuk's exact partials (as Python's math.fsum), rounded at the end.
Real exact_sum(const std::vector<Real>& v) {
  std::vector<Real> p;
  for (Real x : v) {
    std::size_t k = 0;
    for (Real y : p) {
      if (std::fabs(x) < std::fabs(y)) std::swap(x, y);
      const Real hi = x + y, lo = y - (hi - x);
      if (lo != 0) p[k++] = lo;
      x = hi;
    }
    p.resize(k);
    p.push_back(x);
  }
  Real s = 0;
  for (Real y : p) s += y;
  return s;
}

struct Case {
  int dim;
  Int3 n;
};

// The block of d filled with the terms of a permutation of the global cell
// numbers: value of global cell l = term((a l + b) mod N), gcd(a, N) = 1.
ScalarField fill(const Decomposition& d, long a, long b) {
  const Grid& g = d.local_grid();
  ScalarField f = make_cell_field(g, "repro::test");
  auto fh = Kokkos::create_mirror_view(f);
  const long N = g.global_cells();
  const Range3 c = g.cells();
  for (int k = c.lo[2]; k < c.hi[2]; ++k)
    for (int j = c.lo[1]; j < c.hi[1]; ++j)
      for (int i = c.lo[0]; i < c.hi[0]; ++i) {
        const long l = g.global_index(0, i) + long(g.n_global[0]) * (g.global_index(1, j) + long(g.n_global[1]) * g.global_index(2, k));
        fh(i, j, k) = term((a * l + b) % N);
      }
  Kokkos::deep_copy(f, fh);
  return f;
}

Real repro_total(const Decomposition& d, const ScalarField& f) {
  return repro::sum(d, "repro::test_sum", d.local_grid().cells(), KOKKOS_LAMBDA(int i, int j, int k) { return f(i, j, k); });
}

Real naive_total(const Decomposition& d, const ScalarField& f) {
  return d.sum(par_sum("repro::test_naive", d.local_grid().cells(), KOKKOS_LAMBDA(int i, int j, int k) { return f(i, j, k); }));
}

}  // namespace

TEST_CASE("repro::sum gives the same bits on every rank count, split and order", "[repro][mpi]") {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  for (const Case cs : {Case{2, {{37, 29, 1}}}, Case{3, {{13, 11, 9}}}}) {
    const Grid global = make_global_grid(cs.dim, cs.n, 0.1, {{0, 0, 0}}, 2);
    const long N = global.global_cells();
    std::vector<Real> all(N);
    Real mx = 0;
    for (long l = 0; l < N; ++l) all[l] = term(l), mx = std::max(mx, std::fabs(all[l]));
    const Real exact = exact_sum(all);

    Decomposition one(MPI_COMM_SELF, global);  // the whole grid on this rank
    const Real ref = repro_total(one, fill(one, 1, 0));
    INFO("dim " << cs.dim << " exact " << exact << " repro " << ref);
    CHECK(std::fabs(ref - exact) <= N * std::ldexp(mx, -89) + 0x1.0p-52 * std::fabs(exact));

    // Permuted orders on one block: bitwise the same; the naive sum is not.
    bool naive_differs = false;
    const Real naive_ref = naive_total(one, fill(one, 1, 0));
    for (const long a : {N - 1, 5L, 11L}) {
      if (std::gcd(a, N) != 1) continue;
      const ScalarField f = fill(one, a, 3);
      CHECK(repro_total(one, f) == ref);
      naive_differs = naive_differs || naive_total(one, f) != naive_ref;
    }
    CHECK(naive_differs);  // the data is adversarial for a plain sum

    // Every split of the world communicator: bitwise the same as one block.
    std::vector<Int3> splits = {{{size, 1, 1}}, {{1, size, 1}}};
    if (cs.dim == 3) splits.push_back({{1, 1, size}});
    if (size == 4) splits.push_back({{2, 2, 1}});
    for (const Int3 dims : splits) {
      if (dims[0] > cs.n[0] || dims[1] > cs.n[1] || dims[2] > cs.n[2]) continue;
      Decomposition d(MPI_COMM_WORLD, global, {{0, 0, 0}}, dims);
      CHECK(repro_total(d, fill(d, 1, 0)) == ref);
      CHECK(repro_total(d, fill(d, N - 1, 3)) == ref);
    }
  }
}

TEST_CASE("repro::sums: one scale per sum, exact integers, zeros, tiny terms and non-finite terms", "[repro][unit]") {
  const Grid g = make_global_grid(2, {{40, 30, 1}}, 0.1, {{0, 0, 0}}, 2);
  const repro::LocalComm self;
  const Range3 c = g.cells();
  const int n0 = c.lo[0], n1 = c.lo[1], nx = g.n[0];
  Real s[3];
  // Three sums of very different size at once: each keeps its own precision.
  repro::sums<3>(
      self, "repro::test_three", c,
      KOKKOS_LAMBDA(int i, int j, int, Real* t) {
        const long l = (i - n0) + long(nx) * (j - n1);
        t[0] = Real(l + 1);           // 1 + 2 + ... + 1200, exactly
        t[1] = 1e-200 * Real(l + 1);  // the same, scaled
        t[2] = Real(l % 2 ? 1 : -1) * 0x1p660 + 0x1p620 * Real(l % 3);  // exact terms; cancels to 2^620 sum(l % 3)
      },
      s);
  const long n = long(g.n[0]) * g.n[1];
  CHECK(s[0] == Real(n * (n + 1) / 2));
  CHECK(std::fabs(s[1] - 1e-200 * Real(n * (n + 1) / 2)) <= 1e-15 * std::fabs(s[1]));
  long mod3 = 0;
  for (long l = 0; l < n; ++l) mod3 += l % 3;
  CHECK(s[2] == 0x1p620 * Real(mod3));  // bits 41 below the largest term: inside the 90 of the words

  CHECK(repro::sum(self, "repro::test_zero", c, KOKKOS_LAMBDA(int, int, int) { return Real(0); }) == 0);
  const Real tiny = 4.9406564584124654e-324;  // the smallest subnormal: exact multiples
  CHECK(repro::sum(self, "repro::test_tiny", c, KOKKOS_LAMBDA(int, int, int) { return tiny; }) == Real(n) * tiny);
  const Real big = 0x1.fffffffffffffp1010;  // near the top of the range: no overflow in the words
  CHECK(repro::sum(self, "repro::test_big", c, KOKKOS_LAMBDA(int, int, int) { return big; }) == Real(n) * big);
  const int hot = n0 + 3;
  const Real qnan = std::nan(""), inf = HUGE_VAL;
  CHECK(std::isnan(repro::sum(self, "repro::test_nan", c, KOKKOS_LAMBDA(int i, int, int) { return i == hot ? qnan : Real(1); })));
  CHECK(std::isnan(repro::sum(self, "repro::test_inf", c, KOKKOS_LAMBDA(int i, int, int) { return i == hot ? -inf : Real(1); })));
}

// Words::add against the plain three-word truncation of the int64 split
// before it (trunc, subtract, scale by 2^30, three times) plus the rounding
// of the fraction left below the last word: every term's integer total is
// y 2^60 rounded to the nearest integer, ties to even.
TEST_CASE("repro::Words::add rounds every term to the nearest unit of its last word", "[repro][unit]") {
  auto reference = [](Real t, int e) {
    Real y = std::ldexp(t, repro::kWordBits - e);  // the old split's t s0 s1 = t 2^(30-e)
    __int128 tot = 0;
    for (int b = 0; b < 3; ++b) {
      const std::int64_t q = std::int64_t(y);
      tot = tot * (__int128(1) << repro::kWordBits) + q;
      y = (y - Real(q)) * Real(std::int64_t(1) << repro::kWordBits);
    }
    const Real f = y * 0x1p-30;  // the fraction left, |f| < 1, the sign of the term
    const bool odd = (tot & 1) != 0;
    if (f > 0.5 || (f == 0.5 && odd)) tot += 1;
    if (f < -0.5 || (f == -0.5 && odd)) tot -= 1;
    return tot;
  };
  long checked = 0, ties = 0;
  for (long l = 0; l < 200000; ++l) {
    // terms up to max |t| = m, with m's scale; a few at exactly +-m and
    // just below it, the rest spread over 80 binades, at the last word's
    // unit and at exact ties of it
    Real m = std::pow(2.0, double(long(mix(std::uint64_t(l) + 77) % 200) - 100));
    if (l % 23 == 0) m = std::ldexp(1.0, (l & 16) ? 1010 - int(l % 40) : -1000 + int(l % 60));  // scaled units (p = -+512)
    const repro::Scale sc = repro::scale_for(m);
    Real t = term(l) * 1e-20 * m;  // |t| <= m
    if (l % 11 == 0) t = (l & 1) ? -m : m;
    if (l % 13 == 0) t = std::nextafter(m, 0.0) * ((l & 2) ? -1 : 1);
    if (l % 17 == 0) t = std::ldexp(Real(1), sc.e - 91) * ((l & 4) ? -3 : 3);  // around the last word's unit
    if (l % 19 == 0) t = std::ldexp(Real(2 * (l % 1000) + 1), sc.e - 91) * ((l & 8) ? -1 : 1), ++ties;  // half units
    repro::Words<1> w;
    w.add(0, t, sc.s, sc.sigma);
    std::int64_t words[3];
    w.words(1, &sc, words);
    const __int128 tot = (__int128(words[0]) << 60) + (__int128(words[1]) << 30) + words[2];
    REQUIRE(tot == reference(t, sc.e));
    for (int b = 0; b < 3; ++b) REQUIRE(std::abs(words[b]) <= (std::int64_t(1) << repro::kWordBits));
    ++checked;
  }
  CHECK(checked == 200000);
  CHECK(ties > 10000);
}

// sums_scaled with the local maxima from the caller's own kernel gives the
// bits of sums (the fused scale pass of the pressure CG).
TEST_CASE("repro::sums_scaled with the terms' own maxima equals sums", "[repro][unit]") {
  const Grid g = make_global_grid(2, {{64, 48, 1}}, 1.0 / 64, {{0, 0, 0}}, 1);
  ScalarField f = make_cell_field(g, "repro::scaled");
  auto h = Kokkos::create_mirror_view(f);
  long l = 0;
  for (int j = 0; j < g.extent(1); ++j)
    for (int i = 0; i < g.extent(0); ++i) h(i, j, 0) = term(l++);
  Kokkos::deep_copy(f, h);
  const repro::LocalComm c;
  Real two_pass[2], fused[2];
  auto terms = KOKKOS_LAMBDA(int i, int j, int k, Real* t) {
    t[0] = f(i, j, k);
    t[1] = f(i, j, k) * f(i, j, k);
  };
  repro::sums<2>(c, "repro::two_pass", g.cells(), terms, two_pass);
  repro::MaxAbs<2> mx;
  par_reduce(
      "repro::max", g.cells(),
      KOKKOS_LAMBDA(int i, int j, int k, repro::MaxAbs<2>& acc) {
        Real t[2];
        terms(i, j, k, t);
        acc.add(0, t[0]);
        acc.add(1, t[1]);
      },
      repro::Join<repro::MaxAbs<2>>(mx));
  repro::sums_scaled<2>(c, "repro::fused", g.cells(), terms, mx, fused);
  CHECK(fused[0] == two_pass[0]);
  CHECK(fused[1] == two_pass[1]);
  CHECK(two_pass[1] > 0);
}
