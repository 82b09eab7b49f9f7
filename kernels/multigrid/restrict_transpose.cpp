// Restriction as the transpose of the operator-dependent prolongation
// (multigrid_ops.hpp), scaled like the mean of the children (1 / prod r_a):
//
//   b_I = (1 / prod r) mask_I sum_i P_iI r_i,  P_iI = w_i(I) mask_I / den_i,
//
// with w_i(I) the tensor product of (1 - wfar) for the own parent and wfar
// for the far one along every refined axis, and den_i the prolongation's
// renormalisation over active parents. With R proportional to P^T the
// cycle is a symmetric preconditioner whatever the weights are. den_i
// depends on the couplings only, so it is stored once per coefficient update
// (restrict_od_den) and step 1, r_i / den_i, is fused into the residual
// (residual_over_den: one pass over the fine level less per visit); the caller
// exchanges r, and wfar's ghost layer is filled once per coefficient update,
// so that step 2 can read the children of the neighbouring coarse cells
// across a block boundary.
#include "core/par_for.hpp"
#include "kernels/multigrid/multigrid_ops.hpp"

namespace drum::mg {

namespace {

template <int NX, int NY, int NZ>
void store_den(const Transfer& t, const ScalarField& mask_coarse, const ScalarField* wf, const ScalarField& den_f) {
  const Int3 ngf = t.fine.ng, ngc = t.coarse.ng;
  const ScalarField wx = wf[0], wy = wf[1], wz = NZ == 2 ? wf[2] : ScalarField();
  par_for("mg::restrict_od_den", t.fine.cells(), KOKKOS_LAMBDA(int i, int j, int k) {
    const int li = i - ngf[0], lj = j - ngf[1], lk = k - ngf[2];
    const int I = ngc[0] + (NX == 2 ? li / 2 : li), J = ngc[1] + (NY == 2 ? lj / 2 : lj),
              K = ngc[2] + (NZ == 2 ? lk / 2 : lk);
    const int DI = NX == 2 ? ((li & 1) ? 1 : -1) : 0, DJ = NY == 2 ? ((lj & 1) ? 1 : -1) : 0,
              DK = NZ == 2 ? ((lk & 1) ? 1 : -1) : 0;
    const Real fx = NX == 2 ? wx(i, j, k) : Real(0), fy = NY == 2 ? wy(i, j, k) : Real(0),
               fz = NZ == 2 ? wz(i, j, k) : Real(0);
    const Real w[3][2] = {{1 - fx, fx}, {1 - fy, fy}, {1 - fz, fz}};
    Real den = 0;
    for (int c = 0; c < NZ; ++c)
      for (int b = 0; b < NY; ++b)
        for (int a = 0; a < NX; ++a)
          den += w[0][a] * w[1][b] * w[2][c] * mask_coarse(I + a * DI, J + b * DJ, K + c * DK);
    den_f(i, j, k) = den;  // the same products in the same order as prolong_add's den
  });
}

template <int NX, int NY, int NZ>
void gather_transpose(const Transfer& t, const ScalarField& r, const ScalarField& mask_coarse, const ScalarField* wf,
                      const ScalarField& coarse) {
  const Int3 ngf = t.fine.ng, ngc = t.coarse.ng;
  const ScalarField wx = wf[0], wy = wf[1], wz = NZ == 2 ? wf[2] : ScalarField();
  const Real scale = Real(1) / (NX * NY * NZ);
  constexpr int MX = NX == 2 ? 4 : 1, MY = NY == 2 ? 4 : 1, MZ = NZ == 2 ? 4 : 1;
  par_for("mg::restrict_od", t.coarse.cells(), KOKKOS_LAMBDA(int I, int J, int K) {
    if (!(mask_coarse(I, J, K) > 0)) { coarse(I, J, K) = 0; return; }
    const int i0 = ngf[0] + NX * (I - ngc[0]) - (NX == 2 ? 1 : 0), j0 = ngf[1] + NY * (J - ngc[1]) - (NY == 2 ? 1 : 0),
              k0 = ngf[2] + NZ * (K - ngc[2]) - (NZ == 2 ? 1 : 0);
    Real s = 0;
    for (int c = 0; c < MZ; ++c)
      for (int b = 0; b < MY; ++b)
        for (int a = 0; a < MX; ++a) {
          const int i = i0 + a, j = j0 + b, k = k0 + c;
          // the outer offsets (0 and 3) are children of a neighbour: I is their far parent
          const Real ex = NX == 2 ? ((a == 0 || a == 3) ? wx(i, j, k) : 1 - wx(i, j, k)) : Real(1);
          const Real ey = NY == 2 ? ((b == 0 || b == 3) ? wy(i, j, k) : 1 - wy(i, j, k)) : Real(1);
          const Real ez = NZ == 2 ? ((c == 0 || c == 3) ? wz(i, j, k) : 1 - wz(i, j, k)) : Real(1);
          s += ex * ey * ez * r(i, j, k);
        }
    coarse(I, J, K) = scale * s;
  });
}

template <int NX, int NY, int NZ>
void run(int step, const Transfer& t, const ScalarField& r, const ScalarField& mask_coarse, const ScalarField* wf,
         const ScalarField& coarse) {
  if (step == 1)
    store_den<NX, NY, NZ>(t, mask_coarse, wf, r);
  else
    gather_transpose<NX, NY, NZ>(t, r, mask_coarse, wf, coarse);
}

void dispatch(int step, const Transfer& t, const ScalarField& r, const ScalarField& mask_coarse,
              const ScalarField* wf, const ScalarField& coarse) {
  const Int3 q = t.ratio;
  const int code = (q[0] == 2 ? 1 : 0) + (q[1] == 2 ? 2 : 0) + (q[2] == 2 ? 4 : 0);
  switch (code) {
    case 0: run<1, 1, 1>(step, t, r, mask_coarse, wf, coarse); break;
    case 1: run<2, 1, 1>(step, t, r, mask_coarse, wf, coarse); break;
    case 2: run<1, 2, 1>(step, t, r, mask_coarse, wf, coarse); break;
    case 3: run<2, 2, 1>(step, t, r, mask_coarse, wf, coarse); break;
    case 4: run<1, 1, 2>(step, t, r, mask_coarse, wf, coarse); break;
    case 5: run<2, 1, 2>(step, t, r, mask_coarse, wf, coarse); break;
    case 6: run<1, 2, 2>(step, t, r, mask_coarse, wf, coarse); break;
    default: run<2, 2, 2>(step, t, r, mask_coarse, wf, coarse); break;
  }
}

}  // namespace

void restrict_od_den(const Transfer& t, const ScalarField& mask_coarse, const ScalarField wfar[3],
                     const ScalarField& den) {
  dispatch(1, t, den, mask_coarse, wfar, ScalarField());
}

void residual_over_den(const Grid& g, const PoissonCoef& A, const ScalarField& x, const ScalarField& b,
                       const ScalarField& den, const ScalarField& r) {
  // v / den, not v * (1 / den): the bits of the residual followed by the division.
  par_for("mg::residual_over_den", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) {
    const Real v = b(i, j, k) - poisson::apply_at(A, x, i, j, k);
    const Real d = den(i, j, k);
    r(i, j, k) = d > 0 ? v / d : Real(0);
  });
}

void restrict_od_gather(const Transfer& t, const ScalarField& r, const ScalarField& mask_coarse,
                        const ScalarField wfar[3], const ScalarField& coarse) {
  dispatch(2, t, r, mask_coarse, wfar, coarse);
}

}  // namespace drum::mg
