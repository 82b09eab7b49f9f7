// Half-open index boxes [lo, hi) in storage indices (ghost layers included in
// the index space). Loop bounds always come from these, never from literals
// inside kernels.
#pragma once

#include "core/types.hpp"

namespace drum {

struct Range3 {
  Int3 lo{{0, 0, 0}};
  Int3 hi{{0, 0, 0}};

  KOKKOS_INLINE_FUNCTION int extent(int a) const { return hi[a] > lo[a] ? hi[a] - lo[a] : 0; }
  KOKKOS_INLINE_FUNCTION long size() const { return long(extent(0)) * extent(1) * extent(2); }
  KOKKOS_INLINE_FUNCTION bool empty() const { return size() == 0; }
  KOKKOS_INLINE_FUNCTION bool contains(int i, int j, int k) const {
    return i >= lo[0] && i < hi[0] && j >= lo[1] && j < hi[1] && k >= lo[2] && k < hi[2];
  }
  // The same box grown by g layers along every axis where grow[a] is set.
  Range3 grown(int g, Int3 grow = {{1, 1, 1}}) const {
    Range3 r = *this;
    for (int a = 0; a < 3; ++a)
      if (grow[a]) { r.lo[a] -= g; r.hi[a] += g; }
    return r;
  }
};

// The indices 0 <= i < n as a Range3 (j = k = 0): kernels over a list of
// faces or edges, columns or samples (par_for hands such a single row out
// point by point).
inline Range3 range_1d(int n) {
  Range3 r;
  r.hi = {{n, 1, 1}};
  return r;
}

}  // namespace drum
