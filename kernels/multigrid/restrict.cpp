// Restriction of cell values (residuals, volume fractions) and of the face
// couplings (multigrid_ops.hpp). restrict_residual fuses the residual into
// the mean restriction: the fine residual is never stored (one write and one
// read of a fine field less per level visit), the sums are the same.
#include "core/par_for.hpp"
#include "kernels/multigrid/multigrid_ops.hpp"

namespace drum::mg {

void restrict_cells(const Transfer& t, const ScalarField& fine, const ScalarField& coarse) {
  const Int3 r = t.ratio, ngf = t.fine.ng, ngc = t.coarse.ng;
  const Real w = Real(1) / (r[0] * r[1] * r[2]);
  par_for("mg::restrict_cells", t.coarse.cells(), KOKKOS_LAMBDA(int I, int J, int K) {
    const int i = ngf[0] + r[0] * (I - ngc[0]), j = ngf[1] + r[1] * (J - ngc[1]), k = ngf[2] + r[2] * (K - ngc[2]);
    Real s = 0;
    for (int c = 0; c < r[2]; ++c)
      for (int b = 0; b < r[1]; ++b)
        for (int a = 0; a < r[0]; ++a) s += fine(i + a, j + b, k + c);
    coarse(I, J, K) = w * s;
  });
}

void restrict_residual(const Transfer& t, const PoissonCoef& A, const ScalarField& x, const ScalarField& b,
                       const ScalarField& coarse) {
  const Int3 r = t.ratio, ngf = t.fine.ng, ngc = t.coarse.ng;
  const Real w = Real(1) / (r[0] * r[1] * r[2]);
  par_for("mg::restrict_residual", t.coarse.cells(), KOKKOS_LAMBDA(int I, int J, int K) {
    const int i = ngf[0] + r[0] * (I - ngc[0]), j = ngf[1] + r[1] * (J - ngc[1]), k = ngf[2] + r[2] * (K - ngc[2]);
    Real s = 0;
    for (int c = 0; c < r[2]; ++c)
      for (int bb = 0; bb < r[1]; ++bb)
        for (int a = 0; a < r[0]; ++a)
          s += b(i + a, j + bb, k + c) - poisson::apply_at(A, x, i + a, j + bb, k + c);
    coarse(I, J, K) = w * s;
  });
}

void restrict_coefficients(const Transfer& t, const PoissonCoef& fine, const PoissonCoef& coarse) {
  const Int3 r = t.ratio, ngf = t.fine.ng, ngc = t.coarse.ng;
  for (int f = 0; f < t.coarse.dim; ++f) {
    const ScalarField cf = fine.c[f], cc = coarse.c[f];
    Int3 span = r;
    span[f] = 1;  // sub-faces lie across the face, not along its normal
    const Real w = Real(1) / (span[0] * span[1] * span[2]) / Real(r[f] * r[f]);
    par_for("mg::restrict_coefficients", t.coarse.faces(f), KOKKOS_LAMBDA(int I, int J, int K) {
      const int i = ngf[0] + r[0] * (I - ngc[0]), j = ngf[1] + r[1] * (J - ngc[1]),
                k = ngf[2] + r[2] * (K - ngc[2]);
      Real s = 0;
      for (int c = 0; c < span[2]; ++c)
        for (int b = 0; b < span[1]; ++b)
          for (int a = 0; a < span[0]; ++a) s += cf(i + a, j + b, k + c);
      cc(I, J, K) = w * s;
    });
  }
}

}  // namespace drum::mg
