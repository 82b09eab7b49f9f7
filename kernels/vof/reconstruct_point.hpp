// PLIC plane of one cell of the box kernel, pointwise: the normal of the
// scheme S from the 3^d block of alpha (normal_point.hpp; S: 0 ELVIRA, 1 MYC,
// 2 heights else ELVIRA, 3 heights else MYC, 4 MYC / ELVIRA per cell; 3D:
// MYC polished by 3D LVIRA, lvira3_point.hpp) and
// the plane constant of the rectangular cell (plic_point.hpp). Pure cells
// (alpha within kPureEps of 0 or 1) get m = 0 and a = alpha.
#pragma once

#include "kernels/vof/lvira3_point.hpp"
#include "kernels/vof/normal_point.hpp"
#include "kernels/vof/reconstruct_plic.hpp"

namespace drum::vof {

template <int D, int S>
KOKKOS_INLINE_FUNCTION void box_plane(const ScalarField& alpha, int i, int j, int k, Real m[3], Real& a) {
  const Real c = alpha(i, j, k);
  m[0] = m[1] = m[2] = 0;
  if (!(c > kPureEps && c < 1 - kPureEps)) {
    a = c;
    return;
  }
  Real st[27];
  for (int q = 0; q < 27; ++q) st[q] = 0;
  const int rlo = D == 3 ? -1 : 0, rhi = D == 3 ? 1 : 0;
  for (int dr = rlo; dr <= rhi; ++dr)
    for (int dq = -1; dq <= 1; ++dq)
      for (int dp = -1; dp <= 1; ++dp) st[st_index(dp, dq, dr)] = alpha(i + dp, j + dq, k + dr);
  if (D == 2 && S == 4) {
    myc_elvira_normal(alpha, i, j, k, st, m);
    const Real n1 = l1(m);
    for (int d = 0; d < 3; ++d) m[d] /= n1;
  } else {
    interface_normal<D, S>(st, m);
    if (D == 2 && (S == 2 || S == 3) && height_normal(alpha, i, j, k, m)) {
      const Real n1 = l1(m);
      for (int d = 0; d < 3; ++d) m[d] /= n1;
    }
    if (D == 3 && !columns_complete(st, m)) {
      lvira3_polish(st, m);  // exact planes where MYC's columns are truncated
      const Real n1 = l1(m);
      for (int d = 0; d < 3; ++d) m[d] /= n1;
    }
  }
  a = cell_alpha<D>(m, c);
}

}  // namespace drum::vof
