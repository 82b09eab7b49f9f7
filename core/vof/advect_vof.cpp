#include "core/vof/advect_vof.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/fields.hpp"
#include "core/geometry/cut_cell_geometry.hpp"
#include "core/kokkos_compat.hpp"
#include "core/par_for.hpp"
#include "kernels/vof/fill_ghosts.hpp"
#include "kernels/vof/merge_groups.hpp"

namespace drum::vof {

VofAdvector::VofAdvector(const Decomposition& dec, VofOptions opt) : dec_(dec), g_(dec.local_grid()), opt_(opt) {
  allocate();
}

VofAdvector::VofAdvector(const Decomposition& dec, const ScalarField& kappa, const ScalarField aperture[3],
                         VofOptions opt)
    : dec_(dec), g_(dec.local_grid()), opt_(opt), cut_(true) {
  if (!(opt.kappa_merge >= 0 && opt.kappa_merge <= 1))
    throw std::invalid_argument("vof: kappa_merge must lie in [0, 1]");
  met_.kappa_c = kappa;
  for (int f = 0; f < g_.dim; ++f) met_.ap[f] = aperture[f];
  met_.owner = build_merge_groups(g_, kappa, opt.kappa_merge);
  met_.kappa_merge = opt.kappa_merge;
  merged_ = dec.sum(count_merged(g_, met_.owner));
  allocate();
}

VofAdvector::VofAdvector(const Decomposition& dec, const CutCellGeometry& geo, VofOptions opt)
    : VofAdvector(dec, geo.kappa, geo.aperture, opt) {
  met_.open_poly = opt.open_polygon;
  met_.wall_fit = opt.wall_fit;
  met_.wall = geo.metric;
  for (int a = 0; a < 3; ++a) met_.goff[a] = g_.offset[a] - g_.ng[a];
}

void VofAdvector::allocate() {
  if (!(opt_.cfl_max > 0 && opt_.cfl_max <= Real(0.5)))
    throw std::invalid_argument("vof: cfl_max must lie in (0, 0.5] (split PLIC is bounded only up to 1/2)");
  if (g_.dim == 2 && needs_height_ghosts(opt_.normals) && (g_.ng[0] < 4 || g_.ng[1] < 4))
    throw std::invalid_argument("vof: height normals need 4 ghost layers (the grid has " + std::to_string(g_.ng[0]) + ")");
  plic_ = make_plic(g_);
  a_work_ = make_cell_field(g_, "vof::alpha_work");
  cc_ = make_cell_field(g_, "vof::cc");
  if (cut_) room_ = make_cell_field(g_, "vof::room");
}

void VofAdvector::fill_ghosts(const ScalarField& f) const {
  dec_.exchange(f);
  if (cut_) {
    extend_into_walls(g_, met_, f);
    dec_.exchange(f);  // the closed ghost cells get their owner's extension
  }
  for (int a = 0; a < g_.dim; ++a)
    for (int s = 0; s < 2; ++s)
      if (dec_.neighbour(a, s) == MPI_PROC_NULL) fill_zero_gradient(g_, f, a, s);
}

// Per sweep the WY update stays in [0, 1] when neither the volume entering
// nor the volume leaving a cell exceeds half its (group) volume; on uncut
// cells that is |u| dt / h <= 1/2. A merge group counts as one cell (its
// open volume, the flow through all its members' faces; docs/vof.md).
Real VofAdvector::max_cfl(const FaceField& u, Real dt) const {
  Real m = 0;
  const BoxMetric box;
  for (int a = 0; a < g_.dim; ++a) {
    const ScalarField ua = u[a];
    Real ma = 0;
    if (!cut_) {
      par_reduce("vof::max_cfl", g_.faces(a), KOKKOS_LAMBDA(const int i, const int j, const int k, Real& acc) {
        const Real v = kmath::fabs(ua(i, j, k)) * box.aperture(a, i, j, k);
        if (v > acc) acc = v;
      }, Kokkos::Max<Real>(ma));
    } else {
      const CutMetric met = met_;
      par_reduce("vof::max_cfl_cut", g_.cells(), KOKKOS_LAMBDA(const int i, const int j, const int k, Real& acc) {
        const int code = met.owner(i, j, k);
        if (code != kSelf && code != kSelf + 100) return;  // slaves count in their master's group
        Real V, in, out;
        group_flow(met, ua, a, i, j, k, V, in, out);
        const Real v = kmath::max(in, out) / V;
        if (v > acc) acc = v;
      }, Kokkos::Max<Real>(ma));
    }
    m = kmath::max(m, ma);
  }
  return dec_.max(m) * dt / g_.h;
}

VofStats VofAdvector::advect(const ScalarField& alpha, const ScalarField& c, const FaceField& u, Real dt) {
  if (!(dt >= 0) || !std::isfinite(dt)) throw std::invalid_argument("vof::advect: dt must be finite and >= 0");
  VofStats st;
  st.cfl = max_cfl(u, dt);
  if (!std::isfinite(st.cfl)) throw std::runtime_error("vof::advect: non-finite velocity");
  st.substeps = std::max(1, int(std::ceil(st.cfl / opt_.cfl_max * (1 - Real(1e-12)))));
  const bool species = c.size() > 0;
  if (species && q_a_.size() == 0) {
    q_a_ = make_cell_field(g_, "vof::q_a");
    q_b_ = make_cell_field(g_, "vof::q_b");
    c0_ = make_cell_field(g_, "vof::c0");
  }
  ScalarField a_cur = alpha, a_nxt = a_work_, q_cur = q_a_, q_nxt = q_b_;
  const Real dts = dt / st.substeps;
  for (int a = 0; a < g_.dim && record_; ++a) {
    Kokkos::deep_copy(flux_[a], Real(0));
    if (record_q_) Kokkos::deep_copy(flux_q_[a], Real(0));
  }
  for (int s = 0; s < st.substeps; ++s) {
    begin_step(g_, a_cur, species ? c : ScalarField(), cc_, q_cur, c0_);
    substep(a_cur, a_nxt, q_cur, q_nxt, u, dts, species);
    if (species) end_step(g_, a_cur, q_cur, c);
  }
  if (a_cur.data() != alpha.data()) Kokkos::deep_copy(alpha, a_cur);
  for (int a = 0; a < g_.dim && record_; ++a) {
    dec_.exchange(flux_[a], g_, a);
    if (record_q_) dec_.exchange(flux_q_[a], g_, a);
  }
  fill_ghosts(alpha);
  if (species) fill_ghosts(c);
  return st;
}

void VofAdvector::substep(ScalarField& a_cur, ScalarField& a_nxt, ScalarField& q_cur, ScalarField& q_nxt,
                          const FaceField& u, Real dt, bool species) {
  const int D = g_.dim;
  for (int n = 0; n < D; ++n) {
    const int axis = (steps_ % 2 == 0) ? n : D - 1 - n;
    fill_ghosts(a_cur);
    if (species) fill_ghosts(q_cur);
    if (cut_ && met_.open_poly) {
      // Masters, exchange, slaves (their masters may be ghosts), exchange:
      // every donor plane comes from the rank that owns the cell.
      for (int pass = 0; pass < 2; ++pass) {
        reconstruct_plic_cut(g_, g_.cells(), a_cur, plic_, opt_.normals, met_, pass);
        for (int c = 0; c < D; ++c) dec_.exchange(plic_.m[c]);
        dec_.exchange(plic_.a);
      }
    } else {
      Range3 r = g_.cells();
      r.lo[axis] -= 1;
      r.hi[axis] += 1;
      reconstruct_plic(g_, r, a_cur, plic_, opt_.normals);
    }
    SweepFields f;
    f.alpha = a_cur;
    f.alpha_new = a_nxt;
    f.cc = cc_;
    f.u = u[axis];
    if (species) { f.q = q_cur; f.q_new = q_nxt; f.c0 = c0_; }
    if (record_) f.flux = flux_[axis];
    if (record_q_ && species) f.flux_q = flux_q_[axis];
    if (cut_) {
      group_room(g_, met_, u[axis], axis, dt, room_);
      dec_.exchange(room_);
      f.room = room_;
      advect_sweep(g_, met_, plic_, f, axis, dt);
      dec_.exchange(a_nxt);
      if (species) dec_.exchange(q_nxt);
      merge_small_cells(g_, met_, a_nxt, species ? q_nxt : ScalarField(), a_cur, species ? q_cur : ScalarField());
    } else {
      advect_sweep(g_, BoxMetric{}, plic_, f, axis, dt);
      std::swap(a_cur, a_nxt);
      if (species) std::swap(q_cur, q_nxt);
    }
  }
  ++steps_;
}

void VofAdvector::record_fluxes(bool species) {
  record_ = true;
  if (flux_[0].size() == 0) flux_ = FaceField(g_, "vof::flux");
  if (species && flux_q_[0].size() == 0) flux_q_ = FaceField(g_, "vof::flux_q");
  record_q_ = species;
}

Real VofAdvector::granular_volume(const ScalarField& alpha) const {
  const Real hd = g_.cell_volume();
  if (cut_) {
    const ScalarField kappa = met_.kappa_c;
    return dec_.sum(par_sum("vof::granular_volume", g_.cells(),
                            KOKKOS_LAMBDA(const int i, const int j, const int k) { return kappa(i, j, k) * alpha(i, j, k) * hd; }));
  }
  return dec_.sum(par_sum("vof::granular_volume", g_.cells(),
                          KOKKOS_LAMBDA(const int i, const int j, const int k) { return alpha(i, j, k) * hd; }));
}

Real VofAdvector::species_volume(const ScalarField& alpha, const ScalarField& c) const {
  const Real hd = g_.cell_volume();
  const ScalarField kappa = met_.kappa_c;
  const bool cut = cut_;
  return dec_.sum(par_sum("vof::species_volume", g_.cells(), KOKKOS_LAMBDA(const int i, const int j, const int k) {
    return (cut ? kappa(i, j, k) : Real(1)) * c(i, j, k) * alpha(i, j, k) * hd;
  }));
}

void VofAdvector::bounds(const ScalarField& alpha, Real& lo, Real& hi) const {
  const ScalarField kappa = met_.kappa_c;
  const bool cut = cut_;
  Real mn = 0, mx = 0;
  par_reduce("vof::alpha_min", g_.cells(), KOKKOS_LAMBDA(const int i, const int j, const int k, Real& acc) {
    if (cut && !(kappa(i, j, k) > 0)) return;
    if (alpha(i, j, k) < acc) acc = alpha(i, j, k);
  }, Kokkos::Min<Real>(mn));
  par_reduce("vof::alpha_max", g_.cells(), KOKKOS_LAMBDA(const int i, const int j, const int k, Real& acc) {
    if (cut && !(kappa(i, j, k) > 0)) return;
    if (alpha(i, j, k) > acc) acc = alpha(i, j, k);
  }, Kokkos::Max<Real>(mx));
  lo = dec_.min(mn);
  hi = dec_.max(mx);
}

}  // namespace drum::vof
