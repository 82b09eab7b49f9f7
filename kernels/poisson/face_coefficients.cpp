// Face couplings c_f = a_f beta_f / h^2 with beta_f = 1/rho_f (POISSON.md §3):
// the aperture a_f is 1 on uncut faces of a box scene; faces touching a
// closed cell carry nothing; on the box boundary a wall carries nothing, a
// Dirichlet side carries twice the coupling (zero mirror ghost) and a
// periodic side couples to the ghost like an interior face.
#include "core/par_for.hpp"
#include "kernels/poisson/poisson_ops.hpp"

namespace drum::poisson {

namespace {

// Per-face rule shared by both entry points; beta_of(f, i, j, k, inside_lo,
// inside_hi) gives beta on the face.
struct FaceRule {
  Grid g;
  ScalarField kappa, aperture;
  int f;
  int side_lo, side_hi;  // BoundaryType of the two box sides along f
  bool cut;

  // Returns the factor multiplying beta/h^2 (0 for no coupling) and sets
  // which neighbour (-1 lower, +1 upper, 0 both) provides beta.
  KOKKOS_INLINE_FUNCTION Real factor(int i, int j, int k, int& one_side) const {
    const int idx[3] = {i, j, k};
    const int gi = g.global_index(f, idx[f]);
    int il = i, jl = j, kl = k;
    if (f == 0) il -= 1; else if (f == 1) jl -= 1; else kl -= 1;
    one_side = 0;
    Real mult = 1;
    if (gi == 0 || gi == g.n_global[f]) {
      const int side = gi == 0 ? side_lo : side_hi;
      if (side == int(BoundaryType::wall)) return 0;
      if (side == int(BoundaryType::dirichlet)) {
        mult = 2;
        one_side = gi == 0 ? 1 : -1;
      }
    }
    if (!cut) return mult;
    const Real kl_v = one_side == 1 ? Real(1) : kappa(il, jl, kl);
    const Real kr_v = one_side == -1 ? Real(1) : kappa(i, j, k);
    if (!(kl_v > 0) || !(kr_v > 0)) return 0;
    return mult * aperture(i, j, k);
  }
};

FaceRule make_rule(const Grid& g, const PoissonMetric& m, const BoxBoundary& bc, int f) {
  FaceRule r;
  r.g = g;
  r.f = f;
  r.cut = m.has_cut_cells();
  if (r.cut) { r.kappa = m.kappa; r.aperture = m.aperture[f]; }
  r.side_lo = int(bc.side[f][0]);
  r.side_hi = int(bc.side[f][1]);
  return r;
}

}  // namespace

void face_coefficients(const Grid& g, const PoissonMetric& m, const BoxBoundary& bc, const ScalarField& rho,
                       bool harmonic, const PoissonCoef& A) {
  const Real inv_h2 = 1 / (g.h * g.h);
  for (int f = 0; f < g.dim; ++f) {
    const FaceRule rule = make_rule(g, m, bc, f);
    const ScalarField c = A.c[f];
    par_for("poisson::face_coefficients", g.faces(f), KOKKOS_LAMBDA(int i, int j, int k) {
      int one_side = 0;
      const Real fac = rule.factor(i, j, k, one_side);
      const int il = f == 0 ? i - 1 : i, jl = f == 1 ? j - 1 : j, kl = f == 2 ? k - 1 : k;
      Real rho_f = 1;
      if (fac > 0) {
        if (one_side == 1) rho_f = rho(i, j, k);
        else if (one_side == -1) rho_f = rho(il, jl, kl);
        else rho_f = face_density(rho(il, jl, kl), rho(i, j, k), harmonic);
      }
      c(i, j, k) = fac > 0 ? fac / rho_f * inv_h2 : Real(0);
    });
  }
}

void face_coefficients_from_beta(const Grid& g, const PoissonMetric& m, const BoxBoundary& bc,
                                 const ScalarField beta[3], const PoissonCoef& A) {
  const Real inv_h2 = 1 / (g.h * g.h);
  for (int f = 0; f < g.dim; ++f) {
    const FaceRule rule = make_rule(g, m, bc, f);
    const ScalarField c = A.c[f], b = beta[f];
    par_for("poisson::face_coefficients", g.faces(f), KOKKOS_LAMBDA(int i, int j, int k) {
      int one_side = 0;
      const Real fac = rule.factor(i, j, k, one_side);
      c(i, j, k) = fac > 0 ? fac * b(i, j, k) * inv_h2 : Real(0);
    });
  }
}

}  // namespace drum::poisson
