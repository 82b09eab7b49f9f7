// Cell-centred linear prolongation, renormalised over active coarse cells
// (multigrid_ops.hpp). Along a refined axis the child s = 0 leans on the
// lower coarse neighbour, s = 1 on the upper one, with weights 3/4 and 1/4.
#include "core/par_for.hpp"
#include "kernels/multigrid/multigrid_ops.hpp"

namespace drum::mg {

void prolong_add(const Transfer& t, const ScalarField& x_coarse, const ScalarField& mask_coarse,
                 const ScalarField& x_fine, const ScalarField& mask_fine) {
  const Int3 r = t.ratio, ngf = t.fine.ng, ngc = t.coarse.ng;
  par_for("mg::prolong_add", t.fine.cells(), KOKKOS_LAMBDA(int i, int j, int k) {
    if (!(mask_fine(i, j, k) > 0)) return;
    const int li[3] = {i - ngf[0], j - ngf[1], k - ngf[2]};
    int C[3], D[3], n[3];
    for (int a = 0; a < 3; ++a) {
      C[a] = ngc[a] + li[a] / r[a];
      D[a] = r[a] == 2 ? ((li[a] & 1) ? 1 : -1) : 0;
      n[a] = r[a] == 2 ? 2 : 1;
    }
    Real num = 0, den = 0;
    for (int c = 0; c < n[2]; ++c)
      for (int b = 0; b < n[1]; ++b)
        for (int a = 0; a < n[0]; ++a) {
          const int I = C[0] + a * D[0], J = C[1] + b * D[1], K = C[2] + c * D[2];
          const Real w = (a ? Real(0.25) : Real(0.75)) * (b ? Real(0.25) : Real(0.75)) * (c ? Real(0.25) : Real(0.75));
          const Real m = mask_coarse(I, J, K) * w;
          num += m * x_coarse(I, J, K);
          den += m;
        }
    if (den > 0) x_fine(i, j, k) += num / den;
  });
}

}  // namespace drum::mg
