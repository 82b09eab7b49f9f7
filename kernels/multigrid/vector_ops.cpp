// Vector kernels of the Krylov and multigrid cycles (multigrid_ops.hpp),
// fused so that each CG step reads every vector as few times as possible.
#include "core/par_for.hpp"
#include "kernels/multigrid/multigrid_ops.hpp"

namespace drum::mg {

void set_zero(const Grid& g, const ScalarField& x) {
  par_for("mg::set_zero", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) { x(i, j, k) = 0; });
}

Real dot(const Grid& g, const ScalarField& a, const ScalarField& b) {
  return par_sum("mg::dot", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) { return a(i, j, k) * b(i, j, k); });
}

// The maxima are of exactly the terms the solver's dots sum (p q, r r), so
// repro::sums_scaled gives the bits of a two-pass repro::sum.
repro::MaxAbs<1> apply_dot(const Grid& g, const PoissonCoef& A, const ScalarField& p, const ScalarField& q) {
  repro::MaxAbs<1> mx;
  par_reduce_lanes(
      "mg::apply_dot", g.cells(),
      KOKKOS_LAMBDA(int i, int j, int k, int lane, repro::MaxAbs<1>& acc) {
        const Real v = poisson::apply_at(A, p, i, j, k);
        q(i, j, k) = v;
        acc.add(0, p(i, j, k) * v, lane);
      },
      repro::Join<repro::MaxAbs<1>>(mx));
  return mx;
}

repro::MaxAbs<1> cg_update(const Grid& g, Real alpha, const ScalarField& p, const ScalarField& q,
                           const ScalarField& x, const ScalarField& r) {
  repro::MaxAbs<1> mx;
  par_reduce_lanes(
      "mg::cg_update", g.cells(),
      KOKKOS_LAMBDA(int i, int j, int k, int lane, repro::MaxAbs<1>& acc) {
        x(i, j, k) += alpha * p(i, j, k);
        const Real v = r(i, j, k) - alpha * q(i, j, k);
        r(i, j, k) = v;
        acc.add(0, v * v, lane);
      },
      repro::Join<repro::MaxAbs<1>>(mx));
  return mx;
}

void cg_direction(const Grid& g, const ScalarField& z, Real shift, const ScalarField& mask, Real beta,
                  const ScalarField& p) {
  par_for("mg::cg_direction", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) {
    const Real zz = z(i, j, k) - shift * mask(i, j, k);
    z(i, j, k) = zz;
    p(i, j, k) = zz + beta * p(i, j, k);
  });
}

void axpy(const Grid& g, Real a, const ScalarField& x, const ScalarField& y) {
  par_for("mg::axpy", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) { y(i, j, k) += a * x(i, j, k); });
}

void diag_scale(const Grid& g, const PoissonCoef& A, const ScalarField& r, const ScalarField& z) {
  par_for("mg::diag_scale", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) {
    const Real d = poisson::diag_at(A, i, j, k);
    z(i, j, k) = d > 0 ? r(i, j, k) / d : Real(0);
  });
}

void shift_masked(const Grid& g, Real shift, const ScalarField& mask, const ScalarField& x) {
  par_for("mg::shift_masked", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) { x(i, j, k) -= shift * mask(i, j, k); });
}

}  // namespace drum::mg
