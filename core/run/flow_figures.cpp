#include "core/run/flow_figures.hpp"

#include "core/par_for.hpp"

namespace drum {

FlowFigureMeter::FlowFigureMeter(const DrumSetup& s, const rheology::MixtureParams& mix)
    : mix_(mix), rho_(make_cell_field(s.local(), "run::rho")) {}

FlowFigures FlowFigureMeter::compute(DrumSetup& s) const {
  const Grid g = s.local();
  State& st = s.state;
  s.dec->exchange(st.alpha);
  if (st.bidisperse()) s.dec->exchange(st.c);
  rheology::compute_density(g, mix_, st.alpha, st.c, rho_);
  const Real vol = g.cell_volume();
  const ScalarField rho = rho_, kappa = s.geom.kappa, alpha = st.alpha;
  Real ke = 0;
  for (int f = 0; f < g.dim; ++f) {
    const ScalarField uf = st.u[f], af = s.geom.aperture[f];
    const int di = f == 0, dj = f == 1, dk = f == 2;
    ke += par_sum("run::kinetic_energy", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) {
      const Real a = af(i, j, k);
      if (!(a > 0)) return Real(0);
      const Real rho_f = Real(0.5) * (rho(i, j, k) + rho(i - di, j - dj, k - dk));
      const Real u = uf(i, j, k);
      return Real(0.5) * rho_f * u * u * a * vol;
    });
  }
  // rho - (1 - alpha) rho_air = alpha rho_gp: the grains' share of the mixture.
  const Real rho_air = mix_.rho_air;
  const Real mass = par_sum("run::granular_mass", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) {
    const Real a = alpha(i, j, k);
    return kappa(i, j, k) * (rho(i, j, k) - (1 - a) * rho_air) * vol;
  });
  FlowFigures out;
  out.kinetic_energy = s.dec->sum(ke);
  out.granular_mass = s.dec->sum(mass);
  return out;
}

}  // namespace drum
