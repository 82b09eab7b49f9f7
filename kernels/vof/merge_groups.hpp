// Small cut cells, set up once per geometry (docs/vof.md "Small cut cells").
//
// A cell with 0 < kappa < kappa_merge becomes a slave of the most open cell
// of its 3^d block if that one has kappa >= kappa_merge (ties: first in
// (p, q, r) order); that cell becomes a master. Group volumes are then at
// least kappa_merge h^d, so neither the time step nor boundedness depends on
// how small the cut is. A small cell with no such neighbour stays alone
// (count_unmerged reports it). owner codes: vof_metric.hpp. Every code is a
// function of kappa in the 5^d block, so ghosts get the same codes as their
// owners and the groups are identical on any rank count.
// Closed cells (kappa = 0) carry no grains; for the normal stencils they get
// the kappa-weighted mean alpha of their open neighbours (zero normal
// gradient at the wall, i.e. a 90 degree contact angle).
#pragma once

#include "core/grid.hpp"
#include "kernels/vof/vof_metric.hpp"

namespace drum::vof {

View3<int> build_merge_groups(const Grid& g, const ScalarField& kappa, Real kappa_merge);
long count_merged(const Grid& g, const View3<int>& owner);    // slaves among the interior cells
long count_unmerged(const Grid& g, const ScalarField& kappa, const View3<int>& owner, Real kappa_merge);

void extend_into_walls(const Grid& g, const CutMetric& met, const ScalarField& alpha);

// Step bracket of the split advection: cc = [alpha > 1/2] frozen over the
// step; with species, q = c alpha is the transported species-1 fraction and
// c0 = c its frozen copy for the dilatation term. end_step: c = q / alpha
// where there are grains (clamped to [0, 1] against round-off), else c kept.
void begin_step(const Grid& g, const ScalarField& alpha, const ScalarField& c, const ScalarField& cc,
                const ScalarField& q, const ScalarField& c0);
void end_step(const Grid& g, const ScalarField& alpha, const ScalarField& q, const ScalarField& c);

}  // namespace drum::vof
