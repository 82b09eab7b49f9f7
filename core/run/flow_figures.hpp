// Figures of the flow for timeseries.csv, by device reductions:
//
//   kinetic_energy = sum over open faces of 1/2 rho_f u_f^2 a_f h^dim
//                    (MAC energy norm: each velocity component on its own
//                    faces, rho_f = mean of the two cells' mixture density,
//                    a_f the face aperture as its share of the open volume)
//   granular_mass  = sum over cells of kappa alpha rho_gp h^dim
//                    (rho_gp = phi (c rho_p1 + (1 - c) rho_p2) in bi-disperse beds)
// Per metre of depth in 2D; the simulated half drum in 3D. Faces are
// counted once: every block sums the lower faces of its own cells (a face
// shared by two blocks is the lower face of the upper block's cell; the
// box's upper boundary faces are closed, aperture 0).
#pragma once

#include "core/run/drum_setup.hpp"
#include "kernels/rheology/compute_viscosity.hpp"

namespace drum {

struct FlowFigures {
  Real kinetic_energy = 0;  // [J]
  Real granular_mass = 0;   // [kg]
};

class FlowFigureMeter {
 public:
  FlowFigureMeter(const DrumSetup& s, const rheology::MixtureParams& mix);
  // Collective. Refreshes the ghost layers of s.state.alpha (and c): values
  // only, the interior is untouched.
  FlowFigures compute(DrumSetup& s) const;

 private:
  rheology::MixtureParams mix_;
  ScalarField rho_;
};

}  // namespace drum
