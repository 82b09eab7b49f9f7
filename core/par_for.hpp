// The one place that decides the parallel policy of grid kernels.
//
// par_for(label, range, f) calls f(i, j, k) for every index of a Range3 on
// the default execution space. Iteration is x fastest to match the
// LayoutLeft fields. Labels follow "area::kernel".
//
// On a device the range is an MDRange (rank 2 when the z extent is 1, so
// that 2D scenes pay no z work). On a host space (Serial, OpenMP, Threads)
// the work items are the x rows, each a plain loop over i: the compiler
// sees a contiguous inner loop it can vectorise and hoist, which the host
// MDRange's tile iteration hides from it (1.2-1.35x on whole runs in
// Serial, same bits; perf/README.md "Host rows").
#pragma once

#include <string>
#include <type_traits>

#include "core/range.hpp"

namespace drum {

using Policy2 = Kokkos::MDRangePolicy<ExecSpace, Kokkos::Rank<2, Kokkos::Iterate::Left, Kokkos::Iterate::Left>>;
using Policy3 = Kokkos::MDRangePolicy<ExecSpace, Kokkos::Rank<3, Kokkos::Iterate::Left, Kokkos::Iterate::Left>>;

// True where the default execution space runs on the host (rows policy).
constexpr bool kHostRows = std::is_same<ExecSpace::memory_space, Kokkos::HostSpace>::value;

// The rows of a Range3: row l in [0, extent(1) * extent(2)) is (j, k).
struct Rows {
  int j0, k0, nj;
  KOKKOS_INLINE_FUNCTION int j(const long l) const { return j0 + int(l % nj); }
  KOKKOS_INLINE_FUNCTION int k(const long l) const { return k0 + int(l / nj); }
};

inline Kokkos::RangePolicy<ExecSpace, Kokkos::IndexType<long>> row_policy(const Range3& r) {
  return Kokkos::RangePolicy<ExecSpace, Kokkos::IndexType<long>>(0, long(r.extent(1)) * r.extent(2));
}

template <class F>
void par_for(const std::string& label, const Range3& r, const F& f) {
  if (r.empty()) return;
  if constexpr (kHostRows) {
    const Rows rows{r.lo[1], r.lo[2], r.extent(1)};
    const int i0 = r.lo[0], i1 = r.hi[0];
    if (r.extent(1) * r.extent(2) == 1) {
      // A single row (a list of faces, a line): its points are the work
      // items, so that OpenMP threads share it.
      Kokkos::parallel_for(label, Kokkos::RangePolicy<ExecSpace>(i0, i1),
                           [=](const int i) { f(i, rows.j0, rows.k0); });
    } else {
      Kokkos::parallel_for(label, row_policy(r), [=](const long l) {
        const int j = rows.j(l), k = rows.k(l);
        for (int i = i0; i < i1; ++i) f(i, j, k);
      });
    }
  } else if (r.extent(2) == 1) {
    const int k0 = r.lo[2];
    Kokkos::parallel_for(
        label, Policy2({r.lo[0], r.lo[1]}, {r.hi[0], r.hi[1]}),
        KOKKOS_LAMBDA(const int i, const int j) { f(i, j, k0); });
  } else {
    Kokkos::parallel_for(label, Policy3({r.lo[0], r.lo[1], r.lo[2]}, {r.hi[0], r.hi[1], r.hi[2]}), f);
  }
}

// Reduction over a Range3: f(i, j, k, acc) accumulates into acc; the reducer
// decides how partial results combine (Kokkos::Sum, Max, Min, ...).
template <class F, class Reducer>
void par_reduce(const std::string& label, const Range3& r, const F& f, const Reducer& reducer) {
  if (r.empty()) {
    // Kokkos leaves the result untouched for an empty range: set the identity.
    typename Reducer::value_type v;
    reducer.init(v);
    reducer.reference() = v;
    return;
  }
  if constexpr (kHostRows) {
    const Rows rows{r.lo[1], r.lo[2], r.extent(1)};
    const int i0 = r.lo[0], i1 = r.hi[0];
    if (r.extent(1) * r.extent(2) == 1) {
      Kokkos::parallel_reduce(
          label, Kokkos::RangePolicy<ExecSpace>(i0, i1),
          [=](const int i, typename Reducer::value_type& acc) { f(i, rows.j0, rows.k0, acc); }, reducer);
    } else {
      Kokkos::parallel_reduce(
          label, row_policy(r),
          [=](const long l, typename Reducer::value_type& acc) {
            const int j = rows.j(l), k = rows.k(l);
            for (int i = i0; i < i1; ++i) f(i, j, k, acc);
          },
          reducer);
    }
  } else if (r.extent(2) == 1) {
    const int k0 = r.lo[2];
    Kokkos::parallel_reduce(
        label, Policy2({r.lo[0], r.lo[1]}, {r.hi[0], r.hi[1]}),
        KOKKOS_LAMBDA(const int i, const int j, typename Reducer::value_type& acc) { f(i, j, k0, acc); },
        reducer);
  } else {
    Kokkos::parallel_reduce(label, Policy3({r.lo[0], r.lo[1], r.lo[2]}, {r.hi[0], r.hi[1], r.hi[2]}), f,
                            reducer);
  }
}

// Lanes of par_reduce_lanes: 4 on a host (two SSE2 or one AVX register of
// doubles), 1 on a device (its threads are the lanes).
constexpr int kLanes = kHostRows ? 4 : 1;

// par_reduce for a reducer whose join is exact and order-free (the maxima
// of core/repro_sum.hpp): f(i, j, k, lane, acc) with 0 <= lane < kLanes,
// where the lanes of acc are independent accumulators. On a host every row
// fills a row-local value, cell i0 + 4 m + l into lane l, and joins it into
// the thread's at the row's end: -O3 vectorises the independent lanes,
// where it keeps a one-accumulator floating-point max or sum scalar (it may
// not reorder them). On a device lane is 0 and this is par_reduce.
template <class F, class Reducer>
void par_reduce_lanes(const std::string& label, const Range3& r, const F& f, const Reducer& reducer) {
  using V = typename Reducer::value_type;
  if constexpr (kHostRows) {
    if (r.extent(1) * r.extent(2) > 1) {
      const Rows rows{r.lo[1], r.lo[2], r.extent(1)};
      const int i0 = r.lo[0], i1 = r.hi[0];
      Kokkos::parallel_reduce(
          label, row_policy(r),
          [=](const long l, V& acc) {
            const int j = rows.j(l), k = rows.k(l);
            V loc;
            reducer.init(loc);
            int i = i0;
            for (; i + kLanes <= i1; i += kLanes)
              for (int ln = 0; ln < kLanes; ++ln) f(i + ln, j, k, ln, loc);
            for (; i < i1; ++i) f(i, j, k, 0, loc);
            reducer.join(acc, loc);
          },
          reducer);
      return;
    }
  }
  par_reduce(
      label, r, KOKKOS_LAMBDA(const int i, const int j, const int k, V& acc) { f(i, j, k, 0, acc); }, reducer);
}

// Convenience: sum of f(i, j, k) over a range.
template <class F>
Real par_sum(const std::string& label, const Range3& r, const F& f) {
  Real s = 0;
  par_reduce(
      label, r, KOKKOS_LAMBDA(const int i, const int j, const int k, Real& acc) { acc += f(i, j, k); },
      Kokkos::Sum<Real>(s));
  return s;
}

// Prefix scan over 0 <= l < n (stream compaction): f(l, partial, final)
// adds its count to partial and, when final, writes at position partial.
// Returns the total.
template <class F>
long par_scan(const std::string& label, long n, const F& f) {
  long total = 0;
  if (n <= 0) return total;
  Kokkos::parallel_scan(label, Kokkos::RangePolicy<ExecSpace, Kokkos::IndexType<long>>(0, n), f, total);
  return total;
}

}  // namespace drum
