// Reproducible global sums: the same bits on any rank count, any block
// split and any thread order (DESIGN.md §2: identical results on 1 and N
// ranks). A floating-point sum depends on its order, so every dot product
// of a Krylov solver and every gauge mean differed in the last bits between
// 1 and 2 ranks, and the solvers amplified that to 1e-10..1e-6 in the state.
//
// Two passes, exact fixed point (after Demmel & Nguyen's reproducible
// summation, here with integer words):
//   1. M = global max |t| (exact: a max does not depend on order); the scale
//      2^E is the power of two just above M.
//   2. every term y = t 2^(30-E) (|y| < 2^30, exact) is split into three
//      integer words of 30 bits, y = w0 + w1 2^-30 + w2 2^-60 (truncation,
//      exact operations); the words are summed with Kokkos' integer sum and
//      MPI_INT64_T MPI_SUM. Integer addition is associative, so the sums are
//      the same whatever the order; one conversion gives the (correctly
//      rounded) double of the exact integer total.
// Precision: each term loses less than 2^-90 M (bits below 2^(E-90)); the
// result is within n 2^-90 M of the exact sum of n terms, n < 2^33 terms in
// all (the headroom of 30-bit words in int64; more throws). A non-finite
// term makes the result NaN (the callers' checks of !(x > 0) then stop).
// Cost: two launches and two allreduces per call instead of one of each.
//
// Comm: anything with max(Real* v, int n) and sum_exact(std::int64_t* v,
// int n) in place over its ranks (Decomposition, pressure::LevelComm, or
// LocalComm below for one block).
#pragma once

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "core/par_for.hpp"

namespace drum::repro {

constexpr int kWordBits = 30;
constexpr int kWords = 3;
constexpr long kMaxTerms = long(1) << 33;

// N running maxima of |t| (0 is the identity: |t| >= 0; a non-finite term
// gives +inf).
template <int N>
struct MaxAbs {
  Real v[N];
  KOKKOS_INLINE_FUNCTION MaxAbs() {
    for (int a = 0; a < N; ++a) v[a] = 0;
  }
  KOKKOS_INLINE_FUNCTION void add(int a, Real t) {
    const Real m = t < 0 ? -t : t;
    if (!(m <= Real(1.7976931348623157e308))) v[a] = Real(1e308) * Real(10);  // NaN or inf
    else if (m > v[a]) v[a] = m;
  }
  KOKKOS_INLINE_FUNCTION void join(const MaxAbs& o) {
    for (int a = 0; a < N; ++a)
      if (o.v[a] > v[a]) v[a] = o.v[a];
  }
  KOKKOS_INLINE_FUNCTION void join(const volatile MaxAbs& o) volatile {
    for (int a = 0; a < N; ++a)
      if (o.v[a] > v[a]) v[a] = o.v[a];
  }
};

// N fixed-point accumulators of kWords integer words each.
template <int N>
struct Words {
  std::int64_t w[N][kWords];
  KOKKOS_INLINE_FUNCTION Words() {
    for (int a = 0; a < N; ++a)
      for (int b = 0; b < kWords; ++b) w[a][b] = 0;
  }
  // y = t * s0 * s1 with |y| < 2^30: every operation below is exact. The
  // words are w0 = trunc(y), w1 = trunc((y - w0) 2^30), w2 = the next 30
  // bits (truncation towards zero). Two conversions instead of three: since
  // w0 and (y - w0) have the same sign, trunc(y 2^30) = w0 2^30 + w1 (< 2^60,
  // an int64), split by an integer division that truncates the same way;
  // the remainder y 2^30 - h is exact (a double's fractional part; h is
  // exact as a double, y 2^30 being an integer when |y 2^30| >= 2^52).
  KOKKOS_INLINE_FUNCTION void add(int a, Real t, Real s0, Real s1) {
    constexpr std::int64_t unit = std::int64_t(1) << kWordBits;
    static_assert(kWords == 3, "the split below makes three words");
    const Real y1 = t * s0 * s1 * Real(unit);
    const std::int64_t h = std::int64_t(y1);  // truncation towards zero
    const std::int64_t w0 = h / unit;         // truncates towards zero: trunc(y)
    w[a][0] += w0;
    w[a][1] += h - w0 * unit;
    w[a][2] += std::int64_t((y1 - Real(h)) * Real(unit));
  }
  KOKKOS_INLINE_FUNCTION void join(const Words& o) {
    for (int a = 0; a < N; ++a)
      for (int b = 0; b < kWords; ++b) w[a][b] += o.w[a][b];
  }
  KOKKOS_INLINE_FUNCTION void join(const volatile Words& o) volatile {
    for (int a = 0; a < N; ++a)
      for (int b = 0; b < kWords; ++b) w[a][b] += o.w[a][b];
  }
};

// A Kokkos reducer for any T with a default constructor giving the identity
// and join(): the shape of Kokkos::Sum, valid for Kokkos 3.4 and 4.x.
template <class T>
struct Join {
  using reducer = Join<T>;
  using value_type = T;
  using result_view_type = Kokkos::View<value_type, Kokkos::HostSpace, Kokkos::MemoryUnmanaged>;
  result_view_type value;
  KOKKOS_INLINE_FUNCTION explicit Join(value_type& v) : value(&v) {}
  KOKKOS_INLINE_FUNCTION void join(value_type& dest, const value_type& src) const { dest.join(src); }
  KOKKOS_INLINE_FUNCTION void join(volatile value_type& dest, const volatile value_type& src) const {
    dest.join(src);
  }
  KOKKOS_INLINE_FUNCTION void init(value_type& v) const { v = value_type(); }
  KOKKOS_INLINE_FUNCTION value_type& reference() const { return *value.data(); }
  KOKKOS_INLINE_FUNCTION result_view_type view() const { return value; }
  KOKKOS_INLINE_FUNCTION bool references_scalar() const { return true; }
};

// One block, no MPI (unit tests, stand-alone single-block solvers).
struct LocalComm {
  void max(Real*, int) const {}
  void sum_exact(std::int64_t*, int) const {}
};

// The scale of one sum: y = t s0 s1 = t 2^(30-E), split in two factors so
// that neither overflows for any E of a double.
struct Scale {
  int e = 0;
  Real s0 = 0, s1 = 0;
};

inline Scale scale_for(Real max_abs) {
  Scale s;
  if (!(max_abs > 0)) return s;  // all terms zero: words stay 0
  std::frexp(max_abs, &s.e);     // max_abs < 2^e
  const int shift = kWordBits - s.e, half = shift / 2;
  s.s0 = std::ldexp(Real(1), half);
  s.s1 = std::ldexp(Real(1), shift - half);
  return s;
}

// The double nearest the integer total w0 2^60 + w1 2^30 + w2, times 2^(e-90).
inline Real to_real(const std::int64_t* w, const Scale& s) {
  __int128 t = 0;
  for (int b = 0; b < kWords; ++b) t = t * (__int128(1) << kWordBits) + w[b];
  const bool neg = t < 0;
  const unsigned __int128 m = neg ? (unsigned __int128)(-t) : (unsigned __int128)t;
  const Real v = std::ldexp(Real(m), s.e - kWordBits * kWords);
  return neg ? -v : v;
}

// The second pass of sums() alone, for a caller whose own kernel already
// reduced the local MaxAbs of the same terms over r (e.g. a matrix-vector
// product that also yields max |p q|): a max does not depend on the order,
// so the result is the same bits as sums() and one pass over memory less.
template <int N, class Comm, class F>
void sums_scaled(const Comm& comm, const std::string& label, const Range3& r, const F& terms, MaxAbs<N> mx,
                 Real out[N]) {
  comm.max(mx.v, N);
  Scale sc[N];
  bool finite = true;
  for (int a = 0; a < N; ++a) {
    finite = finite && std::isfinite(mx.v[a]);
    sc[a] = scale_for(mx.v[a]);
  }
  if (!finite) {  // every rank sees the same max, so all return here
    for (int a = 0; a < N; ++a) out[a] = std::isfinite(mx.v[a]) ? Real(0) : std::nan("");
    return;
  }
  struct Factors {
    Real s0[N], s1[N];
  } f;
  for (int a = 0; a < N; ++a) f.s0[a] = sc[a].s0, f.s1[a] = sc[a].s1;
  Words<N> acc0;
  par_reduce(
      label, r,
      KOKKOS_LAMBDA(int i, int j, int k, Words<N>& acc) {
        Real t[N];
        terms(i, j, k, t);
        for (int a = 0; a < N; ++a) acc.add(a, t[a], f.s0[a], f.s1[a]);
      },
      Join<Words<N>>(acc0));
  std::int64_t w[N * kWords + 1];
  for (int a = 0; a < N; ++a)
    for (int b = 0; b < kWords; ++b) w[a * kWords + b] = acc0.w[a][b];
  w[N * kWords] = r.size();
  comm.sum_exact(w, N * kWords + 1);
  if (w[N * kWords] >= kMaxTerms)
    throw std::length_error("repro::sums (" + label + "): " + std::to_string(w[N * kWords]) +
                            " terms, more than the 2^33 the 30-bit words hold");
  for (int a = 0; a < N; ++a) out[a] = to_real(w + a * kWords, sc[a]);
}

// out[a] = sum over r (all ranks of comm) of t[a], where terms(i, j, k, t)
// writes the N terms of cell (i, j, k) into Real t[N]. terms must be a pure
// function of the cell (it runs twice).
template <int N, class Comm, class F>
void sums(const Comm& comm, const std::string& label, const Range3& r, const F& terms, Real out[N]) {
  MaxAbs<N> mx;
  par_reduce(
      label + "/scale", r,
      KOKKOS_LAMBDA(int i, int j, int k, MaxAbs<N>& acc) {
        Real t[N];
        terms(i, j, k, t);
        for (int a = 0; a < N; ++a) acc.add(a, t[a]);
      },
      Join<MaxAbs<N>>(mx));
  sums_scaled<N>(comm, label, r, terms, mx, out);
}

// The sum of term(i, j, k) (a pure function of the cell) over r on all ranks.
template <class Comm, class F>
Real sum(const Comm& comm, const std::string& label, const Range3& r, const F& term) {
  Real out[1];
  sums<1>(
      comm, label, r, KOKKOS_LAMBDA(int i, int j, int k, Real* t) { t[0] = term(i, j, k); }, out);
  return out[0];
}

}  // namespace drum::repro
