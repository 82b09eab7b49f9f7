// Momentum advection consistent with the VoF mass fluxes (DESIGN.md §2
// step 4; Rudman 1998, Bussmann et al. 2002 on staggered grids): the
// deviation w is carried as the momentum m_f w_f of the staggered control
// volume around each face, with the mass fluxes of the VoF step:
//
//   M_a = rho_g F_a + rho_air (Q_a - F_a)          per face, units kg / h^d
//         (bi-disperse: rho_g1 F_q + rho_g2 (F_a - F_q) + ...)
//   m_f = (kappa_L rho_L + kappa_R rho_R) / 2      staggered mass
//   staggered fluxes: along f at the two cell centres (M_f(p) + M_f(p +- e_f))/2,
//   along a != f at the two edges (M_a of the two cells' a-faces)/2
//   (m w)^{n+1} = m^n w^n - sum_b Mstag_b w_upwind(b)
//
// With m^n from rho^n and the VoF's own fluxes, m^{n+1} is the staggered mass
// of rho^{n+1} (the VoF's cell update is a flux divergence: its dilatation
// terms sum to cc div u = 0 over a step), so a uniform w stays uniform and
// grains entering an air face bring their own momentum (the inconsistent
// advective form gives them the air's velocity: unstable at density ratio
// 1e3). Upwinding is first order; the step is cut into n sub-steps with the
// masses interpolated linearly, so that each sub-step's outflow stays below
// the control volume's mass. Where the transported mass and the new cells'
// staggered mass disagree by more than a factor 2 (merged small cut cells
// move grains without face fluxes) the face keeps w^n.
#include "core/par_for.hpp"
#include "kernels/momentum/momentum_ops.hpp"

namespace drum::momentum {

void mass_fluxes(const Grid& g, const MassFluxInputs& in, const FaceField& M) {
  const Real s = in.dt / g.h, rg1 = in.rho_g1, rg2 = in.rho_g2, ra = in.rho_air;
  for (int a = 0; a < g.dim; ++a) {
    const ScalarField Ma = M[a], u = in.u[a], ap = in.aperture[a], F = in.F[a];
    const ScalarField Fq = in.Fq[0].size() > 0 ? in.Fq[a] : ScalarField();
    const bool species = Fq.size() > 0, cut = ap.size() > 0;  // box: no apertures, all open
    par_for("momentum::mass_fluxes", g.all_faces(a), KOKKOS_LAMBDA(int i, int j, int k) {
      const Real Q = cut ? u(i, j, k) * s * ap(i, j, k) : u(i, j, k) * s, Fa = F(i, j, k);
      // rho_g2 F + (rho_g1 - rho_g2) F_q: identical species give the mono-disperse bits
      const Real grains = species ? rg2 * Fa + (rg1 - rg2) * Fq(i, j, k) : rg1 * Fa;
      Ma(i, j, k) = grains + ra * (Q - Fa);
    });
  }
}

void transport_step(const Grid& g, const TransportInputs& in, int sub, int nsub, const FaceField& w_new) {
  const Real t0 = Real(sub) / nsub, t1 = Real(sub + 1) / nsub, inv_n = Real(1) / nsub;
  const int dim = g.dim;
  const ScalarField M[3] = {in.M[0], in.M[1], dim == 3 ? in.M[2] : ScalarField()};
  const ScalarField mo = in.mass_old, mn = in.mass_new;
  for (int f = 0; f < dim; ++f) {
    const ScalarField w = in.w[f], wn = w_new[f], Mf = M[f];
    const int fi = f == 0, fj = f == 1, fk = f == 2;
    par_for("momentum::transport", g.faces(f), KOKKOS_LAMBDA(int i, int j, int k) {
      const int li = i - fi, lj = j - fj, lk = k - fk;
      const Real m0 = Real(0.5) * (mo(li, lj, lk) + mo(i, j, k));
      const Real mc = Real(0.5) * (mn(li, lj, lk) + mn(i, j, k));
      const Real wc = w(i, j, k);
      // Along f: the cell centres of R (upper) and L (lower).
      const Real Fp = Real(0.5) * (Mf(i, j, k) + Mf(i + fi, j + fj, k + fk));
      const Real Fm = Real(0.5) * (Mf(li, lj, lk) + Mf(i, j, k));
      Real div = Fp - Fm;
      Real mom = Fp * (Fp > 0 ? wc : w(i + fi, j + fj, k + fk)) - Fm * (Fm > 0 ? w(li, lj, lk) : wc);
      // Mass and momentum entering (in, mom_in) and mass leaving (out).
      Real out = kmath::max(Fp, Real(0)) - kmath::min(Fm, Real(0));
      Real in = kmath::max(Fm, Real(0)) - kmath::min(Fp, Real(0));
      Real mom_in = (Fm > 0 ? Fm * w(li, lj, lk) : Real(0)) - (Fp < 0 ? Fp * w(i + fi, j + fj, k + fk) : Real(0));
      for (int a = 0; a < dim; ++a) {
        if (a == f) continue;
        const int ai = a == 0, aj = a == 1, ak = a == 2;
        const ScalarField Ma = M[a];
        const Real Gp = Real(0.5) * (Ma(i + ai, j + aj, k + ak) + Ma(li + ai, lj + aj, lk + ak));
        const Real Gm = Real(0.5) * (Ma(i, j, k) + Ma(li, lj, lk));
        div += Gp - Gm;
        mom += Gp * (Gp > 0 ? wc : w(i + ai, j + aj, k + ak)) - Gm * (Gm > 0 ? w(i - ai, j - aj, k - ak) : wc);
        out += kmath::max(Gp, Real(0)) - kmath::min(Gm, Real(0));
        in += kmath::max(Gm, Real(0)) - kmath::min(Gp, Real(0));
        mom_in += (Gm > 0 ? Gm * w(i - ai, j - aj, k - ak) : Real(0)) - (Gp < 0 ? Gp * w(i + ai, j + aj, k + ak) : Real(0));
      }
      const Real ma = m0 - t0 * div, mb = m0 - t1 * div, mend = m0 - div;
      const bool ok = mb > 0 && mend > Real(0.5) * mc && mend < 2 * mc;
      // The explicit upwind update is a convex combination of wc and the
      // upwind neighbours only while a sub-step's outflow stays within the
      // control volume's mass (ma >= out / n). The VoF's split sweeps can
      // pass grains through an air cell within one step (in the x sweep, out
      // in the y sweep): then the staggered volume between that cell and an
      // air neighbour sees a throughput of 10-40 times its own mass with
      // little net change (the corner of test_emptied_pressure.cpp: -351 m/s
      // from |w| < 2.3 m/s in one step, docs/stepper.md). There the outflow
      // is taken at the new value (implicit upwind), which keeps the convex
      // combination: w_new = (ma wc + mom_in / n) / (ma + in / n).
      const bool convex = ma * nsub >= out;
      wn(i, j, k) = !ok ? wc : convex ? (ma * wc - inv_n * mom) / mb : (ma * wc + inv_n * mom_in) / (ma + inv_n * in);
    });
  }
}

}  // namespace drum::momentum
