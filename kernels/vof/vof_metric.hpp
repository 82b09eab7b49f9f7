// The cell metric the VoF kernels are templated on (STYLE.md: cut cells are
// a metric). A box scene passes BoxMetric, whose kappa and apertures are the
// constant 1 the compiler folds away, so box cases pay nothing for cut
// cells; a drum passes CutMetric with the open volume fraction kappa of
// every cell and the aperture of every face (core/geometry).
//
// Small cut cells are merged (docs/vof.md): a cell with kappa < kappa_merge
// is a "slave" of its most open neighbour in the 3^d block (the "master");
// after every sweep a group shares one alpha, (sum of granular volumes) /
// (sum of open volumes), so no small volume ever divides a flux. owner holds
// for every cell the offset to its master packed as (p+1) + 3(q+1) + 9(r+1)
// (13 = itself, -1 = closed cell).
#pragma once

#include "core/types.hpp"

namespace drum::vof {

constexpr int kSelf = 13;
constexpr int kClosed = -1;

struct BoxMetric {
  static constexpr bool cut = false;
  static constexpr Real kappa_merge = 0;
  KOKKOS_INLINE_FUNCTION Real kappa(int, int, int) const { return 1; }
  KOKKOS_INLINE_FUNCTION Real aperture(int, int, int, int) const { return 1; }
  KOKKOS_INLINE_FUNCTION int owner_code(int, int, int) const { return kSelf; }
};

struct CutMetric {
  static constexpr bool cut = true;
  ScalarField kappa_c;       // open volume fraction per cell (ghosts included)
  ScalarField ap[3];         // aperture per face family
  View3<int> owner;          // merge groups (see above)
  Real kappa_merge = Real(0.5);
  KOKKOS_INLINE_FUNCTION int owner_code(int i, int j, int k) const { return owner(i, j, k); }
  KOKKOS_INLINE_FUNCTION Real kappa(int i, int j, int k) const { return kappa_c(i, j, k); }
  KOKKOS_INLINE_FUNCTION Real aperture(int f, int i, int j, int k) const { return ap[f](i, j, k); }
};

KOKKOS_INLINE_FUNCTION void unpack_offset(int code, int& p, int& q, int& r) {
  p = code % 3 - 1;
  q = (code / 3) % 3 - 1;
  r = code / 9 - 1;
}

}  // namespace drum::vof
