#include "kernels/vof/advect_sweep.hpp"

#include "core/par_for.hpp"
#include "kernels/vof/cut_plic_point.hpp"
#include "kernels/vof/plic_point.hpp"

namespace drum::vof {

namespace {

// Volume Q (units of h^d) and granular volume F through the face of family
// `axis` with storage index (i, j, k): donor below the face if u > 0.
template <int D, class Metric>
KOKKOS_INLINE_FUNCTION void face_flux(const Metric& met, const ScalarField& u, const ScalarField& alpha,
                                      const ScalarField& q, const ScalarField& m0, const ScalarField& m1,
                                      const ScalarField& m2, const ScalarField& pa, const ScalarField& room,
                                      int axis, Real cfl_scale,
                                      int i, int j, int k, Real& Q, Real& F, Real& Fq) {
  const Real s = u(i, j, k) * cfl_scale;  // |u| dt / h with sign
  Q = s * met.aperture(axis, i, j, k);
  F = 0;
  Fq = 0;
  if (Q == 0) return;
  const bool up = s > 0;
  const int di = up && axis == 0 ? i - 1 : i, dj = up && axis == 1 ? j - 1 : j, dk = up && axis == 2 ? k - 1 : k;
  const Real c = alpha(di, dj, dk);
  Real g = c;
  if (c > kPureEps && c < 1 - kPureEps) {
    const Real m[3] = {m0(di, dj, dk), m1(di, dj, dk), D == 3 ? m2(di, dj, dk) : Real(0)};
    bool done = false;
    if constexpr (Metric::cut) {
      // Open polygon of a cut donor: the slab is clipped by the wall chord
      // like the plane was solved (cut_plic_point.hpp), so a line that is
      // exact in the cell gives the exact granular part of the slab.
      Poly P;
      if (met.open_poly && m[0] == 0 && m[1] == 0 && m[2] == 0) {
        g = c;  // an unresolved group (cut_plic_point.hpp): a uniform mixture
        done = true;
      } else if (met.open_poly && cut_region(met, di, dj, dk, P)) {
        Real gran, open;
        poly_slab<D>(P, m, pa(di, dj, dk), axis, up ? s : -s, up, gran, open);
        if (open > 0) { g = gran / open; done = true; }
      }
    }
    if (!done) g = slab_fraction<D>(m, pa(di, dj, dk), axis, up ? s : -s, up);
  }
  if constexpr (Metric::cut) {
    // The merge shares alpha over a group, so the group is the donor: limit
    // this face's grains and air to the group's content times the face's
    // share of the group's outflow (so the group never gives more than it
    // holds, whatever the PLIC slab says near the wall).
    const Real R = room(di, dj, dk);
    g = kmath::clamp(g, kmath::max(Real(0), 1 - (1 - c) * R), kmath::min(Real(1), c * R));
  }
  F = g * Q;
  // Species with the grains: c_d F, c_d = q / alpha of the donor. A donor
  // with alpha <= eps gives F = alpha Q (g = c above), so its species share
  // is q Q: leaving it out kept its species while its grains left, and the
  // few round-off grains then held q >> alpha (species drift 1.5e-12 over
  // the 1000-step open-polygon cut-cell run; 3e-15 so).
  if (q.size() > 0) Fq = c > kPureEps ? (q(di, dj, dk) / c) * F : q(di, dj, dk) * Q;
}

template <int D, class Metric>
void sweep(const Grid& g, const Metric& met, const Plic& plic, const SweepFields& f, int axis, Real dt) {
  const ScalarField alpha = f.alpha, q = f.q, an = f.alpha_new, qn = f.q_new, cc = f.cc, c0 = f.c0, u = f.u;
  const ScalarField m0 = plic.m[0], m1 = plic.m[1], m2 = plic.m[2], pa = plic.a, room = f.room;
  const Real cfl_scale = dt / g.h;
  const bool species = q.size() > 0;
  const ScalarField flux = f.flux, flux_q = f.flux_q;
  const bool record = flux.size() > 0, record_q = species && flux_q.size() > 0;
  const int ei = axis == 0, ej = axis == 1, ek = axis == 2;
  const int last = g.cells().hi[axis] - 1;
  par_for("vof::advect_sweep", g.cells(), KOKKOS_LAMBDA(const int i, const int j, const int k) {
    const Real V = met.kappa(i, j, k);
    if (Metric::cut && V <= 0) {
      an(i, j, k) = 0;
      if (species) qn(i, j, k) = 0;
      return;
    }
    Real Ql, Fl, Fql, Qh, Fh, Fqh;
    face_flux<D>(met, u, alpha, q, m0, m1, m2, pa, room, axis, cfl_scale, i, j, k, Ql, Fl, Fql);
    face_flux<D>(met, u, alpha, q, m0, m1, m2, pa, room, axis, cfl_scale, i + ei, j + ej, k + ek, Qh, Fh, Fqh);
    if (record) {
      flux(i, j, k) += Fl;
      if (record_q) flux_q(i, j, k) += Fql;
      if ((axis == 0 ? i : axis == 1 ? j : k) == last) {
        flux(i + ei, j + ej, k + ek) += Fh;
        if (record_q) flux_q(i + ei, j + ej, k + ek) += Fqh;
      }
    }
    const Real dil = cc(i, j, k) * (Qh - Ql);
    const Real w = V * alpha(i, j, k) + (Fl - Fh) + dil;
    an(i, j, k) = Metric::cut ? w : w / V;
    if (species) {
      const Real wq = V * q(i, j, k) + (Fql - Fqh) + c0(i, j, k) * dil;
      qn(i, j, k) = Metric::cut ? wq : wq / V;
    }
  });
}

}  // namespace

void advect_sweep(const Grid& g, const BoxMetric& met, const Plic& plic, const SweepFields& f, int axis, Real dt) {
  if (g.dim == 3) sweep<3>(g, met, plic, f, axis, dt);
  else sweep<2>(g, met, plic, f, axis, dt);
}

void advect_sweep(const Grid& g, const CutMetric& met, const Plic& plic, const SweepFields& f, int axis, Real dt) {
  if (g.dim == 3) sweep<3>(g, met, plic, f, axis, dt);
  else sweep<2>(g, met, plic, f, axis, dt);
}

void group_room(const Grid& g, const CutMetric& met, const ScalarField& u, int axis, Real dt, const ScalarField& room) {
  const Real cfl_scale = dt / g.h;
  const CutMetric m = met;
  par_for("vof::group_room", g.cells(), KOKKOS_LAMBDA(const int i, const int j, const int k) {
    Real V, in, out;
    group_flow(m, u, axis, i, j, k, V, in, out);
    out *= cfl_scale;
    room(i, j, k) = out > 0 ? V / out : Real(1e30);
  });
}

void merge_small_cells(const Grid& g, const CutMetric& met, const ScalarField& w, const ScalarField& w_q,
                       const ScalarField& alpha, const ScalarField& q) {
  const ScalarField kappa = met.kappa_c;
  const View3<int> owner = met.owner;
  const bool species = w_q.size() > 0;
  const int rz = g.dim == 3 ? 1 : 0;
  par_for("vof::merge_small_cells", g.cells(), KOKKOS_LAMBDA(const int i, const int j, const int k) {
    const int code = owner(i, j, k);
    if (code == kClosed) return;  // closed cells keep their wall-extension value
    if (code == kSelf) {
      const Real V = kappa(i, j, k);
      alpha(i, j, k) = w(i, j, k) / V;
      if (species) q(i, j, k) = w_q(i, j, k) / V;
      return;
    }
    int mi = i, mj = j, mk = k;
    if (code != kSelf + 100) {
      int p, qq, r;
      unpack_offset(code, p, qq, r);
      mi += p; mj += qq; mk += r;
    }
    // Sum over the group in a fixed order, so every member gets the same bits.
    Real sw = 0, swq = 0, sv = 0;
    for (int r = -rz; r <= rz; ++r)
      for (int qq = -1; qq <= 1; ++qq)
        for (int p = -1; p <= 1; ++p) {
          const int ci = mi + p, cj = mj + qq, ck = mk + r;
          const int oc = owner(ci, cj, ck);
          const bool member = (p == 0 && qq == 0 && r == 0) ? true : (oc == (1 - p) + 3 * (1 - qq) + 9 * (1 - r));
          if (!member) continue;
          sw += w(ci, cj, ck);
          sv += kappa(ci, cj, ck);
          if (species) swq += w_q(ci, cj, ck);
        }
    alpha(i, j, k) = sw / sv;
    if (species) q(i, j, k) = swq / sv;
  });
}

}  // namespace drum::vof
