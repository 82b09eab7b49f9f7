// Everything a drum run builds from its scene before the first step: the
// global grid enclosing the drum, the rank's block (Decomposition), the exact
// cut-cell geometry, and the state (flat bed at rest, or a checkpoint).
#pragma once

#include <memory>

#include "core/decomposition.hpp"
#include "core/geometry/cut_cell_geometry.hpp"
#include "core/scene/scene.hpp"
#include "core/state.hpp"

namespace drum {

struct DrumSetup {
  Grid global;
  DrumShape shape;
  std::unique_ptr<Decomposition> dec;
  CutCellGeometry geom;
  State state;

  const Grid& local() const { return dec->local_grid(); }
};

// Collective over comm. Throws InputError when the scene's grid cannot be
// built or decomposed (e.g. too many ranks for the cells).
DrumSetup make_drum_setup(const Scene& scene, MPI_Comm comm);

// Global figures of a state, for the summary and the time series.
struct StateFigures {
  Real granular_volume = 0;  // sum kappa alpha h^dim (per unit depth in 2D)
  Real fill = 0;             // granular volume / drum cross-section (x half-length in 3D)
  Real alpha_min = 0, alpha_max = 0;  // over open cells
};
StateFigures state_figures(const DrumSetup& s);

}  // namespace drum
