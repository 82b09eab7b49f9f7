// Multigrid cycles, coarsest-level solve and the flexible preconditioned CG
// of the pressure solver (poisson_solver.hpp).
//
// Flexible CG (Notay 2000, FCG(1)): beta = -alpha (z_{k+1}, q_k) / (z_k, r_k),
// which tolerates a preconditioner that is not exactly symmetric (the inner
// coarsest CG). In the singular case every preconditioned residual is
// projected orthogonal to the constants on active cells.
#include <cmath>

#include "core/par_for.hpp"
#include "core/pressure/poisson_solver.hpp"
#include "core/repro_sum.hpp"

namespace drum::pressure {

// Every global sum of the solver is a repro::sum: the same bits on any rank
// count, so no iteration count or stopping test differs between 1 and N
// ranks. The fused kernels apply_dot and cg_update return the local max of
// the terms of the dot that follows, its scale pass (repro::sums_scaled).
Real global_dot(const LevelComm& c, const Grid& g, const ScalarField& a, const ScalarField& b) {
  return repro::sum(c, "pressure::dot", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) { return a(i, j, k) * b(i, j, k); });
}

// The same sum when the kernel that wrote a or b already reduced max |a b|
// (apply_dot, cg_update): the same bits, one pass less.
Real global_dot(const LevelComm& c, const Grid& g, const ScalarField& a, const ScalarField& b,
                const repro::MaxAbs<1>& local_max) {
  Real out[1];
  repro::sums_scaled<1>(
      c, "pressure::dot", g.cells(), KOKKOS_LAMBDA(int i, int j, int k, Real* t) { t[0] = a(i, j, k) * b(i, j, k); },
      local_max, out);
  return out[0];
}

// x_zero: x is 0 on entry (the caller skipped set_zero), so the first
// colour runs as smooth_red_black_zero: no halo exchange and no read of x
// before it, the same bits.
void PoissonSolver::smooth(int l, int sweeps, bool forward, bool x_zero) {
  MgLevel& L = levels_[l];
  for (int s = 0; s < sweeps; ++s)
    for (int c = 0; c < 2; ++c) {
      const int colour = forward ? c : 1 - c;
      if (x_zero && s == 0 && c == 0) {
        mg::smooth_red_black_zero(L.g, L.A, L.x, L.b, colour);
        continue;
      }
      L.comm.exchange(L.g, L.x);
      mg::smooth_red_black(L.g, L.A, L.x, L.b, colour);
    }
}

Real PoissonSolver::masked_mean(int l, const ScalarField& v) const {
  const MgLevel& L = levels_[l];
  const ScalarField m = L.mask;
  Real s[2];
  repro::sums<2>(
      L.comm, "pressure::masked_mean", L.g.cells(),
      KOKKOS_LAMBDA(int i, int j, int k, Real* t) {
        t[0] = v(i, j, k) * m(i, j, k);
        t[1] = m(i, j, k) * m(i, j, k);
      },
      s);
  return s[1] > 0 ? s[0] / s[1] : Real(0);
}

// Jacobi-CG to 1e-10 on the (small) coarsest level: b -> x.
void PoissonSolver::coarse_solve(int l) {
  MgLevel& L = levels_[l];
  const Grid& g = L.g;
  // b stays as it is (an F-cycle visits this level twice with the same b):
  // the projection acts on the residual copy r.
  Kokkos::deep_copy(L.r, L.b);
  if (singular_) mg::shift_masked(g, masked_mean(l, L.r), L.mask, L.r);
  mg::set_zero(g, L.x);
  Real bb = global_dot(L.comm, g, L.r, L.r);
  if (!(bb > 0)) return;
  mg::diag_scale(g, L.A, L.r, cz_);
  Kokkos::deep_copy(cp_, cz_);
  Real rz = global_dot(L.comm, g, L.r, cz_);
  const long max_it = 4 * g.global_cells() + 50;
  for (long it = 0; it < max_it && rz > 0; ++it) {
    L.comm.exchange(g, cp_);
    const Real pq = global_dot(L.comm, g, cp_, cq_, mg::apply_dot(g, L.A, cp_, cq_));
    if (!(pq > 0)) break;
    const Real alpha = rz / pq;
    const Real rr = global_dot(L.comm, g, L.r, L.r, mg::cg_update(g, alpha, cp_, cq_, L.x, L.r));
    if (rr <= 1e-20 * bb) break;
    mg::diag_scale(g, L.A, L.r, cz_);
    const Real rz_new = global_dot(L.comm, g, L.r, cz_);
    mg::cg_direction(g, cz_, 0, L.mask, rz_new / rz, cp_);
    rz = rz_new;
  }
  if (singular_) mg::shift_masked(g, masked_mean(l, L.x), L.mask, L.x);
}

// One cycle on level l: improves x_l for A x_l = b_l (x_l may be nonzero).
// x_zero: x_l is 0 by definition and its memory not yet set (the first visit
// of a level from the residual); the cycle writes every cell of it.
void PoissonSolver::cycle(int l, CycleType type, bool x_zero) {
  MgLevel& L = levels_[l];
  if (!L.comm.member()) return;
  if (x_zero && opt_.pre_smooth < 1) {  // no first half-sweep to fold the zero into
    mg::set_zero(L.g, L.x);
    x_zero = false;
  }
  if (l + 1 == int(levels_.size())) { coarse_solve(l); return; }
  if (L.gather_next) {
    // Level l moves to rank 0 whole (the same grid, level l + 1 there): b
    // and x go there, the cycle runs on them, x comes back. One rank runs
    // the same operations on the same numbers at level l, so the result is
    // the same bits on any rank count (a correction from the residual would
    // differ by round-off, and an F-cycle's second visit to a coarsest level
    // solves from zero on one rank).
    MgLevel& C = levels_[l + 1];
    L.agg.gather(L.b, C.b, -1);
    if (!x_zero) L.agg.gather(L.x, C.x, -1);  // x_zero is the same on every rank
    if (C.comm.member()) cycle(l + 1, type, x_zero);
    L.agg.scatter(C.x, L.x);
    return;
  }
  MgLevel& C = levels_[l + 1];
  const mg::Transfer t = transfer(l);
  smooth(l, opt_.pre_smooth, true, x_zero);
  L.comm.exchange(L.g, L.x);
  if (opt_.operator_dependent && opt_.transpose_restriction) {
    mg::residual_over_den(L.g, L.A, L.x, L.b, L.den, L.r);
    L.comm.exchange(L.g, L.r);
    mg::restrict_od_gather(t, L.r, C.mask, L.wfar, C.b);
  } else if (L.g.dim == 3) {
    // 3D: residual, then the mean of the children, two streaming passes.
    // The fused restrict_residual reads ~30 fine rows at once per coarse row
    // (8 children, 7-point stencil, 5 fields) and ran latency-bound, at a
    // third of the rate of the two passes (drum_perf --filter residual); the
    // same bits (restrict_residual sums exactly these r).
    poisson::compute_residual(L.g, L.A, L.x, L.b, L.r);
    mg::restrict_cells(t, L.r, C.b);
  } else {
    mg::restrict_residual(t, L.A, L.x, L.b, C.b);
  }
  // the coarse correction starts from 0 (cycle(.., true) instead of set_zero)
  if (type == CycleType::V) {
    cycle(l + 1, CycleType::V, true);
  } else if (type == CycleType::W) {
    cycle(l + 1, CycleType::W, true);
    cycle(l + 1, CycleType::W, false);
  } else {
    cycle(l + 1, CycleType::F, true);
    cycle(l + 1, CycleType::V, false);
  }
  C.comm.exchange(C.g, C.x);
  mg::prolong_add(t, C.x, C.mask, L.x, L.mask, opt_.operator_dependent ? L.wfar : nullptr);
  smooth(l, opt_.post_smooth, false, false);
}

void PoissonSolver::precondition(const ScalarField& r, const ScalarField& z) {
  MgLevel& L = levels_[0];
  L.b = r;
  L.x = z;
  cycle(0, opt_.cycle, true);  // z = 0 folded into the first half-sweep
}

// Flexible MG-CG on the finest level; x holds the guess, r = b - A x on entry.
int PoissonSolver::solve_cg(const ScalarField& x, const ScalarField& r, Real bnorm) {
  const MgLevel& L = levels_[0];
  const Grid& g = L.g;
  const Real m_sum = global_dot(L.comm, g, L.mask, L.mask);
  Real rr = global_dot(L.comm, g, r, r);
  auto project = [&](const ScalarField& z, const ScalarField& q, Real& zr, Real& zq) {
    Real s[5];  // {z r, z q, z mask, q mask, r mask}
    repro::sums<5>(L.comm, "pressure::cg_sums", g.cells(), mg::CgSumTerms{z, r, q, L.mask}, s);
    const Real shift = singular_ && m_sum > 0 ? s[2] / m_sum : Real(0);
    zr = s[0] - shift * s[4];
    zq = s[1] - shift * s[3];
    return shift;
  };
  precondition(r, z_);
  Real rz = 0, zq = 0;
  Kokkos::deep_copy(p_, 0.0);
  mg::cg_direction(g, z_, project(z_, q_, rz, zq), L.mask, 0, p_);
  int it = 0;
  while (it < opt_.max_iterations && std::sqrt(rr) > opt_.tol * bnorm) {
    L.comm.exchange(g, p_);
    const Real pq = global_dot(L.comm, g, p_, q_, mg::apply_dot(g, L.A, p_, q_));
    if (!(pq > 0) || !(rz > 0)) break;
    const Real alpha = rz / pq;
    rr = global_dot(L.comm, g, r, r, mg::cg_update(g, alpha, p_, q_, x, r));
    ++it;
    if (std::sqrt(rr) <= opt_.tol * bnorm) break;
    precondition(r, z_);
    Real rz_new = 0;
    const Real shift = project(z_, q_, rz_new, zq);
    const Real beta = -alpha * zq / rz;
    mg::cg_direction(g, z_, shift, L.mask, beta, p_);
    rz = rz_new;
  }
  return it;
}

SolveStats PoissonSolver::solve(const ScalarField& rhs, const ScalarField& p) {
  SolveStats st;
  MgLevel& L = levels_[0];
  const Grid& g = L.g;
  const ScalarField b = b0_, m = L.mask;
  par_for("pressure::negate_rhs", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) { b(i, j, k) = -rhs(i, j, k) * m(i, j, k); });
  if (singular_ && weight_sum_ > 0) {  // compatible right-hand side, weights kappa on active cells
    const Real mean = global_dot(L.comm, g, b, m) / weight_sum_;
    if (metric_.has_cut_cells()) {
      const ScalarField kap = metric_.kappa;
      par_for("pressure::compatible_rhs", g.cells(),
              KOKKOS_LAMBDA(int i, int j, int k) { b(i, j, k) -= mean * (m(i, j, k) * kap(i, j, k)); });
    } else {
      par_for("pressure::compatible_rhs", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) { b(i, j, k) -= mean * m(i, j, k); });
    }
    st.compatibility = -mean;
  }
  const Real bnorm = std::sqrt(global_dot(L.comm, g, b, b));
  st.rhs_norm = bnorm;
  par_for("pressure::mask_guess", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) { p(i, j, k) *= m(i, j, k); });
  if (!(bnorm > 0)) {
    mg::set_zero(g, p);
    st.converged = true;
    return st;
  }
  L.comm.exchange(g, p);
  poisson::compute_residual(g, L.A, p, b, r0_);
  Real rr = global_dot(L.comm, g, r0_, r0_);
  st.initial_residual = std::sqrt(rr) / bnorm;
  if (opt_.krylov) {
    // Restart from the true residual if the recursive one drifted below it
    // (tiny cut cells and the density jump make A ill-conditioned).
    for (int restart = 0; restart < 3; ++restart) {
      st.iterations += solve_cg(p, r0_, bnorm);
      L.comm.exchange(g, p);
      poisson::compute_residual(g, L.A, p, b, r0_);
      rr = global_dot(L.comm, g, r0_, r0_);
      if (std::sqrt(rr) <= opt_.tol * bnorm || st.iterations >= opt_.max_iterations) break;
    }
  } else {
    while (st.iterations < opt_.max_iterations && std::sqrt(rr) > opt_.tol * bnorm) {
      precondition(r0_, z_);
      mg::axpy(g, 1, z_, p);
      L.comm.exchange(g, p);
      poisson::compute_residual(g, L.A, p, b, r0_);
      rr = global_dot(L.comm, g, r0_, r0_);
      ++st.iterations;
    }
  }
  if (singular_) mg::shift_masked(g, masked_mean(0, p), m, p);
  L.comm.exchange(g, p);
  poisson::compute_residual(g, L.A, p, b, r0_);
  rr = global_dot(L.comm, g, r0_, r0_);
  st.final_residual = std::sqrt(rr) / bnorm;
  st.converged = st.final_residual <= opt_.tol * (1 + 1e-6);
  return st;
}

Real PoissonSolver::residual_norm(const ScalarField& rhs, const ScalarField& p) {
  MgLevel& L = levels_[0];
  const ScalarField b = b0_, m = L.mask;
  par_for("pressure::negate_rhs", L.g.cells(), KOKKOS_LAMBDA(int i, int j, int k) { b(i, j, k) = -rhs(i, j, k) * m(i, j, k); });
  L.comm.exchange(L.g, p);
  poisson::compute_residual(L.g, L.A, p, b, r0_);
  return std::sqrt(global_dot(L.comm, L.g, r0_, r0_));
}

void PoissonSolver::shift_to_zero_mean(const ScalarField& p, const ScalarField& w) const {
  const MgLevel& L = levels_[0];
  const ScalarField m = L.mask;
  Real s[2];
  repro::sums<2>(
      L.comm, "pressure::gauge", L.g.cells(),
      KOKKOS_LAMBDA(int i, int j, int k, Real* t) {
        t[0] = w(i, j, k) * m(i, j, k) * p(i, j, k);
        t[1] = w(i, j, k) * m(i, j, k);
      },
      s);
  if (s[1] > 0) mg::shift_masked(L.g, s[0] / s[1], m, p);
}

}  // namespace drum::pressure
