// The lagged pressure p^n of cells the VoF step has just emptied of grains
// (docs/stepper.md, "Emptied cells").
//
// The predictor is incremental: it applies -grad p^n. A cell that held
// grains at step n carries a granular pressure (rho_g g depth, tens to
// hundreds of Pa); once the VoF step has left it pure air, its pressure is
// the air's. Left stale, that p^n pushes the air (rho_air ~ 1e-3 rho_g) to
// tens or hundreds of m/s in the next predictor. In the cells with
// alpha^n > a_air >= alpha^{n+1} (emptied):
//   reset  p = 0, the air gauge (mean of p over pure-air cells)
//   air    p = rho_air (Phi - <Phi>_air), the air at rest in the rotating
//          frame in the gauge of p^n (<Phi>_air: the kappa-weighted mean of
//          Phi over the cells pure air at step n, the gauge's cells), so the
//          emptied cell joins its air neighbours without a jump
//   scale  p = p_air + (p^n - p_air) alpha^{n+1} / alpha^n, p_air as in air,
//          in every cell that held grains and lost some (continuous in
//          alpha^{n+1}; emptied cells get p_air)
// Those three decide by the threshold a_air which cells change. blend
// (emptied_point.hpp) does not: p = p^n - L (p^n - p_air) in every cell,
// L continuous in alpha^n and alpha^{n+1} (0 where alpha did not fall or
// ends above blend_alpha), p_air = rho_air Phi + C with the gauge-free
// C = <p^n - rho_air Phi> weighted by kappa max(0, 1 - alpha^n / a_air):
// the air at rest in p^n's own gauge, each weight continuous in alpha.
// Every other cell keeps p^n bit for bit (a bed at rest). Interior cells of
// the block only; the caller exchanges p.
#include "core/par_for.hpp"
#include "kernels/momentum/emptied_point.hpp"
#include "kernels/momentum/momentum_ops.hpp"

namespace drum::momentum {

namespace {

// blend: every cell, continuous in both alphas; counts the cells that held
// more than a_air and now hold at most a_air (a statistic only).
long blend_emptied_pressure(const Grid& g, const EmptiedInputs& in, const ScalarField& p) {
  const ScalarField a0 = in.alpha_old, a1 = in.alpha_new, ph = in.phi, pp = p;
  const Real a_w = in.air_alpha, a_e = in.blend_alpha, rho_air = in.rho_air, gauge = in.air_gauge;
  return long(par_sum("momentum::blend_emptied_pressure", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) {
    const Real old_a = a0(i, j, k), new_a = a1(i, j, k);
    const Real loss = emptied_loss(old_a, new_a, a_w, a_e);
    if (loss > 0) {
      const Real p0 = pp(i, j, k);
      pp(i, j, k) = p0 - loss * (p0 - (rho_air * ph(i, j, k) + gauge));
    }
    return old_a > a_w && new_a <= a_w ? Real(1) : Real(0);
  }));
}

}  // namespace

long relax_emptied_pressure(const Grid& g, const EmptiedInputs& in, const ScalarField& p) {
  if (in.mode == EmptiedMode::blend) return blend_emptied_pressure(g, in, p);
  const ScalarField a0 = in.alpha_old, a1 = in.alpha_new, ph = in.phi, pp = p;
  const Real tol = in.air_alpha, rho_air = in.rho_air, phi_air = in.phi_air;
  const int mode = int(in.mode);
  return long(par_sum("momentum::relax_emptied_pressure", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) {
    const Real old_a = a0(i, j, k), new_a = a1(i, j, k);
    if (!(new_a < old_a && old_a > tol)) return Real(0);
    const bool emptied = new_a <= tol;
    const Real p_air = rho_air * (ph(i, j, k) - phi_air);
    if (mode == int(EmptiedMode::scale)) {
      const Real r = emptied ? Real(0) : new_a / old_a;
      pp(i, j, k) = p_air + (pp(i, j, k) - p_air) * r;
    } else if (emptied) {
      pp(i, j, k) = mode == int(EmptiedMode::air) ? p_air : Real(0);
    }
    return emptied ? Real(1) : Real(0);
  }));
}

}  // namespace drum::momentum
