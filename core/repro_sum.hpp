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
//   2. every term y = t 2^(30-E) (|y| < 2^30, exact) is rounded to the
//      nearest multiple of 2^-60 and split into three integer words,
//      y ~ w0 + w1 2^-30 + w2 2^-60 (|w| <= 2^30), by exact double
//      operations; the words are summed as 64-bit integers (Kokkos, then
//      MPI_INT64_T MPI_SUM). Integer addition is associative, so the sums
//      are the same whatever the order; one conversion gives the (correctly
//      rounded) double of the exact integer total.
// Precision: each term is off by at most 2^-91 M (half of 2^(E-90)); the
// result is within n 2^-91 M of the exact sum of n terms, n < 2^33 terms in
// all (the headroom of the words in int64; more throws). A non-finite term
// makes the result NaN (the callers' checks of !(x > 0) then stop).
// Cost: two launches and two allreduces per call instead of one of each.
//
// Comm: anything with max(Real* v, int n) and sum_exact(std::int64_t* v,
// int n) in place over its ranks (Decomposition, pressure::LevelComm, or
// LocalComm below for one block).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "core/kokkos_compat.hpp"
#include "core/par_for.hpp"

namespace drum::repro {

constexpr int kWordBits = 30;
constexpr int kWords = 3;
constexpr long kMaxTerms = long(1) << 33;

// N running maxima of |t| in kLanes lanes (par_reduce_lanes; 0 is the
// identity: |t| >= 0), and beside each a sum of t - t: 0, or NaN once a
// term was inf or NaN; value() is then +inf. No branch: the lanes vectorise.
template <int N>
struct MaxAbs {
  Real v[N][kLanes];
  Real nf[N][kLanes];
  KOKKOS_INLINE_FUNCTION MaxAbs() {
    for (int a = 0; a < N; ++a)
      for (int l = 0; l < kLanes; ++l) v[a][l] = nf[a][l] = 0;
  }
  KOKKOS_INLINE_FUNCTION void add(int a, Real t, int lane = 0) {
    const Real m = kmath::fabs(t);
    v[a][lane] = m > v[a][lane] ? m : v[a][lane];  // a NaN leaves v; nf has it
    nf[a][lane] += t - t;
  }
  // The maximum over the lanes (+inf where a term was not finite).
  KOKKOS_INLINE_FUNCTION Real value(int a) const {
    Real m = v[a][0], f = nf[a][0];
    for (int l = 1; l < kLanes; ++l) m = v[a][l] > m ? v[a][l] : m, f += nf[a][l];
    return f == 0 ? m : Real(1e308) * Real(10);
  }
  KOKKOS_INLINE_FUNCTION void join(const MaxAbs& o) {
    for (int a = 0; a < N; ++a)
      for (int l = 0; l < kLanes; ++l) {
        v[a][l] = o.v[a][l] > v[a][l] ? o.v[a][l] : v[a][l];
        nf[a][l] += o.nf[a][l];
      }
  }
  KOKKOS_INLINE_FUNCTION void join(const volatile MaxAbs& o) volatile {
    for (int a = 0; a < N; ++a)
      for (int l = 0; l < kLanes; ++l) {
        v[a][l] = o.v[a][l] > v[a][l] ? o.v[a][l] : v[a][l];
        nf[a][l] += o.nf[a][l];
      }
  }
};

// The bits of a double as an integer (memcpy: the defined way to look at
// them; compilers make it a register move).
KOKKOS_INLINE_FUNCTION std::uint64_t bits_of(Real x) {
  std::uint64_t u;
  memcpy(&u, &x, sizeof u);
  return u;
}

// sigma = 1.5 2^52 u: for |x| < 2^51 u, T = x + sigma is rounded to the
// multiple of u nearest x (the sum's ulp is u; ties to even, a function of
// x alone since sigma is fixed), T - sigma is that multiple exactly, and
// the bits of T are those of sigma plus it over u, so the word is had
// without a double->int64 conversion (which does not vectorise without
// AVX-512). kSigma is the one of u = 1.
constexpr Real kSigma = 6755399441055744.0;

// N fixed-point accumulators of kWords words each: sums, modulo 2^64, of
// the bits of T = sigma + word (words() subtracts the count times the bits
// of sigma). Unsigned integer sums: any order gives the same bits, and
// compilers vectorise them (where a double sum must keep its order).
template <int N>
struct Words {
  std::uint64_t w[N][kWords];
  KOKKOS_INLINE_FUNCTION Words() {
    for (int a = 0; a < N; ++a)
      for (int b = 0; b < kWords; ++b) w[a][b] = 0;
  }
  // x0 = t s with |x0| < 2^30 u0 (Scale below: s a power of two, u_b =
  // 2^-30b u0 the unit of word b, sigma[b] = 1.5 2^52 u_b); every operation
  // is exact: w0 = nearest(x0 / u0), x1 = x0 - w0 u0 (|x1| <= 2^29 u1), w1 =
  // nearest(x1 / u1), x2 = x1 - w1 u1, w2 = nearest(x2 / u2). In units of u2
  // the total w0 2^60 + w1 2^30 + w2 is x0 / u2 rounded to the nearest
  // integer (ties to even: the upper words add an even integer). Scaling
  // the units instead of the term takes no multiply between the words.
  KOKKOS_INLINE_FUNCTION void add(int a, Real t, Real s, const Real* sigma) {
    static_assert(kWords == 3, "the split below makes three words");
    const Real x0 = t * s;
    const Real T0 = x0 + sigma[0];
    const Real x1 = x0 - (T0 - sigma[0]);
    const Real T1 = x1 + sigma[1];
    const Real x2 = x1 - (T1 - sigma[1]);
    const Real T2 = x2 + sigma[2];
    w[a][0] += bits_of(T0);
    w[a][1] += bits_of(T1);
    w[a][2] += bits_of(T2);
  }
  // The signed word sums of `count` terms (|sum| < 2^63: exact); sigma[a]
  // the sigmas of sum a.
  template <class S>
  void words(long count, const S* scale, std::int64_t* out) const {
    for (int a = 0; a < N; ++a)
      for (int b = 0; b < kWords; ++b)
        out[a * kWords + b] = std::int64_t(w[a][b] - std::uint64_t(count) * bits_of(scale[a].sigma[b]));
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

// The scale of one sum, max |t| < 2^e: the words' units are u_b =
// 2^(e + p - 30 (b + 1)) for terms t s, s = 2^p. p = 0 (no scaling) unless
// a sigma would leave the normal range (sigma[0] = 1.5 2^(e + p + 22) <=
// 2^1023 needs e + p <= 1001, sigma[2] = 1.5 2^(e + p - 38) >= 2^-1022
// needs e + p >= -984): then p = -+512. The words are those of t 2^(30-e)
// with units 1, 2^-30, 2^-60, whatever p.
struct Scale {
  int e = 0;
  Real s = 0;  // all terms zero: x0 = 0, the words stay 0
  Real sigma[kWords] = {kSigma, kSigma, kSigma};
};

inline Scale scale_for(Real max_abs) {
  Scale s;
  if (!(max_abs > 0)) return s;
  std::frexp(max_abs, &s.e);  // max_abs < 2^e
  const int p = s.e > 1001 ? -512 : (s.e < -984 ? 512 : 0);
  s.s = std::ldexp(Real(1), p);
  for (int b = 0; b < kWords; ++b) s.sigma[b] = std::ldexp(kSigma, s.e + p - kWordBits * (b + 1));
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
  Real m[N];
  for (int a = 0; a < N; ++a) m[a] = mx.value(a);
  comm.max(m, N);
  Scale sc[N];
  bool finite = true;
  for (int a = 0; a < N; ++a) {
    finite = finite && std::isfinite(m[a]);
    sc[a] = scale_for(m[a]);
  }
  if (!finite) {  // every rank sees the same max, so all return here
    for (int a = 0; a < N; ++a) out[a] = std::isfinite(m[a]) ? Real(0) : std::nan("");
    return;
  }
  struct Factors {
    Real s[N], sigma[N][kWords];
  } f;
  for (int a = 0; a < N; ++a) {
    f.s[a] = sc[a].s;
    for (int b = 0; b < kWords; ++b) f.sigma[a][b] = sc[a].sigma[b];
  }
  Words<N> acc0;
  par_reduce(
      label, r,
      KOKKOS_LAMBDA(int i, int j, int k, Words<N>& acc) {
        Real t[N];
        terms(i, j, k, t);
        for (int a = 0; a < N; ++a) acc.add(a, t[a], f.s[a], f.sigma[a]);
      },
      Join<Words<N>>(acc0));
  std::int64_t w[N * kWords + 1];
  acc0.words(r.size(), sc, w);
  w[N * kWords] = r.size();
  comm.sum_exact(w, N * kWords + 1);
  if (w[N * kWords] >= kMaxTerms)
    throw std::length_error("repro::sums (" + label + "): " + std::to_string(w[N * kWords]) +
                            " terms, more than the 2^33 the words hold");
  for (int a = 0; a < N; ++a) out[a] = to_real(w + a * kWords, sc[a]);
}

// out[a] = sum over r (all ranks of comm) of t[a], where terms(i, j, k, t)
// writes the N terms of cell (i, j, k) into Real t[N]. terms must be a pure
// function of the cell (it runs twice).
template <int N, class Comm, class F>
void sums(const Comm& comm, const std::string& label, const Range3& r, const F& terms, Real out[N]) {
  MaxAbs<N> mx;
  par_reduce_lanes(
      label + "/scale", r,
      KOKKOS_LAMBDA(int i, int j, int k, int lane, MaxAbs<N>& acc) {
        Real t[N];
        terms(i, j, k, t);
        for (int a = 0; a < N; ++a) acc.add(a, t[a], lane);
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
