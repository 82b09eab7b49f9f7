#include "core/run/instability.hpp"

#include <fmt/format.h>

#include <cmath>

namespace drum {

InstabilityLimits instability_limits(const Scene& scene, Real gravity) {
  InstabilityLimits lim;
  const Real R = scene.drum.radius;
  lim.u_bound = 100 * (std::fabs(scene.drum.omega) * R + std::sqrt(gravity * R));
  lim.poisson_residual = 1e3 * scene.solver.poisson_tol;
  lim.viscous_residual = 1e3 * scene.solver.viscous_tol;
  return lim;
}

namespace {
std::string solver_problem(const char* which, Real residual, Real bound) {
  if (!std::isfinite(residual)) return fmt::format("the {} solve returned a non-finite residual", which);
  if (residual > bound)
    return fmt::format("the {} solve diverged: relative residual {:.3g} above {:.3g} (1e3 x its tolerance)", which,
                       residual, bound);
  return "";
}
}  // namespace

std::string instability(const StepStats& st, const StateFigures& fig, const InstabilityLimits& lim) {
  if (st.nonfinite > 0) return fmt::format("{} non-finite values of u or p", st.nonfinite);
  if (!(st.max_u <= lim.u_bound))
    return fmt::format("max |u| = {:.3g} m/s above the bound {:.3g} m/s (100 (|Omega| R + sqrt(g R)))", st.max_u,
                       lim.u_bound);
  if (!(fig.alpha_min >= -lim.alpha_slack && fig.alpha_max <= 1 + lim.alpha_slack))
    return fmt::format("alpha left [0, 1]: min {:.17g}, max {:.17g}", fig.alpha_min, fig.alpha_max);
  std::string s = solver_problem("Poisson", st.poisson_residual, lim.poisson_residual);
  if (s.empty()) s = solver_problem("viscous", st.viscous_residual, lim.viscous_residual);
  return s;
}

}  // namespace drum
