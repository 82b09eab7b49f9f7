// One directionally split sweep of the geometric VoF along `axis`
// (Weymouth & Yue, J. Comput. Phys. 229, 2010), conservative and bounded:
//
//   V alpha' = V alpha + F(lo) - F(hi) + cc (Q(hi) - Q(lo))
//   V q'     = V q     + c_d F(lo) - c_d F(hi) + c0 cc (Q(hi) - Q(lo))
//
// V = kappa h^d the open volume, Q = u dt a_f h^(d-1) the volume through a
// face (aperture a_f), F = g Q its granular part, g the PLIC fraction of the
// donor slab of width |u| dt next to the face, q = c alpha the species-1
// volume fraction and c_d = q/alpha of the donor (so a uniform c stays
// uniform). cc = 1 where alpha > 1/2 at the start of the whole step, 0
// elsewhere, and c0 = c then: both are frozen over the sweeps of a step, so
// the dilatation terms sum to cc div(u) = 0 over a step and alpha, q are
// conserved to round-off; with |u| dt / h <= 1/2 per sweep alpha stays in
// [0, 1]. Each face flux is computed by both neighbours from the same data,
// so it is bitwise the same on both sides (no flux array, no atomics).
// Cut cells (CutMetric): the sweep writes the granular volume W = V alpha' /
// h^d instead, and merge_small_cells turns W into alpha per merge group.
#pragma once

#include "core/grid.hpp"
#include "kernels/vof/reconstruct_plic.hpp"
#include "kernels/vof/vof_metric.hpp"

namespace drum::vof {

struct SweepFields {
  ScalarField alpha, q;          // start of the sweep (q empty without species)
  ScalarField alpha_new, q_new;  // result (W for cut metrics)
  ScalarField cc, c0;            // frozen over the step (c0 empty without species)
  ScalarField u;                 // face velocity of the sweep axis
  ScalarField room;              // cut metric: group_room of this sweep (ghosts exchanged)
  // Optional (empty: not recorded): the granular volume F and the species-1
  // volume through each face of the sweep axis, in units of h^d, ADDED to
  // these face fields (the momentum transport reads the step's sums). Every
  // face of the block is written, its upper boundary face included.
  ScalarField flux, flux_q;
};

void advect_sweep(const Grid& g, const BoxMetric& met, const Plic& plic, const SweepFields& f, int axis, Real dt);
void advect_sweep(const Grid& g, const CutMetric& met, const Plic& plic, const SweepFields& f, int axis, Real dt);

// Cut metric only: room = V_g / (outflow of the group in this sweep) per
// cell, V_g and the outflow those of its merge group (vof_metric.hpp
// group_flow): a donor face gives at most c room times its own outflow in
// grains and (1 - c) room in air, so a group never gives more than it holds.
// Interior cells only; exchange it before the sweep (identical on any rank count).
void group_room(const Grid& g, const CutMetric& met, const ScalarField& u, int axis, Real dt, const ScalarField& room);

// Cut metric only: alpha (and q) of every open cell from the W of its merge
// group; reads W one layer around the cells (halo exchange W first).
void merge_small_cells(const Grid& g, const CutMetric& met, const ScalarField& w, const ScalarField& w_q,
                       const ScalarField& alpha, const ScalarField& q);

}  // namespace drum::vof
