// Geometric VoF advection of one time step on a decomposed grid: the sweep
// sequence (halo exchange, wall values, PLIC reconstruction, split sweep,
// small-cell merge) of kernels/vof, sub-cycled so that every sweep has
// |u| dt_sub / h <= cfl_max (1/2: split PLIC with the Weymouth-Yue
// dilatation term is bounded only up to there), sweep order alternated
// every sub-step (x y z, then z y x). DESIGN.md section 2 step 2.
//
//   advect_vof(vof, alpha, c, u, dt) -> substeps taken
//
// alpha is the granular volume fraction of the open part of each cell, c the
// species-1 concentration in the grains (empty View: mono-disperse). u must
// be discretely divergence free (sum_f a_f u_f A_f = 0 per cell) for mass to
// be conserved to round-off; its ghost faces must be valid (exchanged).
#pragma once

#include "core/decomposition.hpp"
#include "kernels/vof/advect_sweep.hpp"

namespace drum {
struct CutCellGeometry;
}

namespace drum::vof {

struct VofOptions {
  Real cfl_max = Real(0.5);     // per sweep
  Real kappa_merge = Real(0.5);  // cut cells below this open fraction are merged
  Normals2D normals = Normals2D::elvira;
  // Drum (CutCellGeometry constructor): planes and donor slabs of the cells
  // near the wall in the open polygon of each cut cell, one plane per merge
  // group (docs/vof.md "Cut cells"); false: the whole rectangular cell.
  bool open_polygon = true;
  // Open polygon, 2D: each group's normal fitted to the block's open regions
  // (exact for any line, but it lays a phase the neighbours do not hold
  // along the wall, where the wall drags it on: docs/vof.md); false: the
  // scheme's normal with the walls' 90 degree contact angle.
  bool wall_fit = false;
};

// Height (and myc_elvira) normals read 7-cell columns around the donor cells (one layer
// outside the block): the grid needs 4 ghost layers for the result to be the
// same on any rank count.
inline bool needs_height_ghosts(Normals2D n) {
  return n == Normals2D::height || n == Normals2D::height_myc || n == Normals2D::myc_elvira;
}

struct VofStats {
  int substeps = 0;
  Real cfl = 0;  // max |u| dt / h of the whole step (before sub-cycling; cut cells: max(in, out) / V)
};

class VofAdvector {
 public:
  // Box scene: no cut cells.
  VofAdvector(const Decomposition& dec, VofOptions opt = {});
  // Drum scene: kappa per cell and aperture per face family of this block
  // (ghosts included, as core/geometry builds them).
  // This constructor keeps the rectangular-cell PLIC (no wall description).
  VofAdvector(const Decomposition& dec, const ScalarField& kappa, const ScalarField aperture[3], VofOptions opt = {});
  // Drum scene with the wall: opt.open_polygon selects the open-polygon PLIC.
  VofAdvector(const Decomposition& dec, const CutCellGeometry& geo, VofOptions opt = {});

  VofStats advect(const ScalarField& alpha, const ScalarField& c, const FaceField& u, Real dt);

  // Ghost layers of a cell field: halo exchange, zero gradient at box walls,
  // and (cut cells) closed cells given the mean of their open neighbours.
  void fill_ghosts(const ScalarField& f) const;

  // Global sums over the open volume: sum kappa alpha h^d and sum kappa c alpha h^d.
  Real granular_volume(const ScalarField& alpha) const;
  Real species_volume(const ScalarField& alpha, const ScalarField& c) const;
  // Global min and max of alpha over open interior cells.
  void bounds(const ScalarField& alpha, Real& lo, Real& hi) const;

  bool has_cut_cells() const { return cut_; }
  const CutMetric& cut_metric() const { return met_; }
  long merged_cells() const { return merged_; }  // global count of slave cells
  long steps() const { return steps_; }
  // The sweep order of the next sub-step follows the parity of this counter;
  // a stepper sets it from its step number so that a restarted run sweeps in
  // the same order as an uninterrupted one.
  void set_sequence(long n) { steps_ = n; }
  // From the next advect() on, every step also records the granular volume
  // (and species-1 volume) through each face summed over its sweeps and
  // sub-steps, in units of h^d, ghost faces exchanged: the mass fluxes the
  // momentum transport must use to be consistent with the VoF.
  void record_fluxes(bool species);
  const FaceField& granular_flux() const { return flux_; }
  const FaceField& species_flux() const { return flux_q_; }

 private:
  const Decomposition& dec_;
  Grid g_;
  VofOptions opt_;
  bool cut_ = false;
  CutMetric met_;
  long merged_ = 0;
  long steps_ = 0;
  Plic plic_;
  ScalarField a_work_, q_a_, q_b_, cc_, c0_, room_;
  FaceField flux_, flux_q_;
  bool record_ = false, record_q_ = false;

  void allocate();
  Real max_cfl(const FaceField& u, Real dt) const;
  void substep(ScalarField& a_cur, ScalarField& a_nxt, ScalarField& q_cur, ScalarField& q_nxt, const FaceField& u,
               Real dt, bool species);
};

inline VofStats advect_vof(VofAdvector& vof, const ScalarField& alpha, const ScalarField& c, const FaceField& u, Real dt) {
  return vof.advect(alpha, c, u, dt);
}

}  // namespace drum::vof
