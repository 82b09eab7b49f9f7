// The implicit viscous solve of the time step (DESIGN.md §2 step 4):
//
//   (rho_f / dt) u - div(2 eta D(u)) = rhs   on the x, y (z) faces,
//   u = Omega x r on the no-slip walls (drum, 3D end wall), symmetry/free-slip
//   and periodic box sides (stencils and closures in kernels/viscous/).
//
// Solved for the deviation u' = u - Omega x r (D(Omega x r) = 0, so a rigid
// rotation is an exact solution whatever eta) by GMRES (Saad 2003, §9.3.2),
// right-preconditioned with one geometric multigrid V-cycle M^-1 per
// iteration: x = x0 + M^-1 (V y). The V-cycle is a fixed linear operator
// within a solve (fixed sweep counts, stiff face lists set once per solve,
// no tolerance inside), so the one basis V suffices; FGMRES (the bases V and
// Z = M^-1 V, twice the memory, one V-cycle less per restart cycle) is
// ViscousOptions::flexible. Levels coarsened by 2 while every block allows
// it (an odd count to ceil(n / 2) at a no-slip box end) and down to the
// first level small enough for the exact coarse solve (coarse_direct), coefficients
// rediscretised on every level (rho_f and eta averaged, edge eta re-averaged, the wall distances of the
// coarse grid itself), symmetric red-black Gauss-Seidel by face family on
// rows assembled once per solve (ViscousOptions::assembled).
// Build once per geometry, update() when rho_f or eta change, solve() every
// step; every solve returns its statistics. The relative residual is
// ||rhs - A u||_2 / ||rhs||_2 over the unknown faces (absolute if rhs = 0).
#pragma once

#include <memory>
#include <vector>

#include "core/decomposition.hpp"
#include "core/viscous/coarse_direct.hpp"
#include "core/viscous/viscous_walls.hpp"
#include "kernels/viscous/viscous_ops.hpp"

namespace drum::viscous {

struct SolveStats {
  int iterations = 0;  // Krylov iterations (the V-cycles of the basis)
  Real initial_residual = 0, final_residual = 0;  // relative, recomputed from A
  bool converged = false;
};

struct ViscousOptions {
  int pre_sweeps = 4, post_sweeps = 4;
  int coarse_sweeps = 40;  // symmetric sweeps on the coarsest level (coarse_direct = 0 or not used)
  // 1: the hierarchy ends at the first level below the finest whose global
  // unknown count is at most coarse_direct_max, and that level is solved
  // exactly (CoarseDirect: banded LU of the whole level on every rank), so
  // the depth and the bits do not depend on the rank count wherever every
  // rank count in use reaches that level; where none is reached (a block
  // that cannot halve first, a periodic side, matrix-free rows, the
  // one-level hierarchy) the coarse_sweeps stay. 0: coarsen while every block
  // allows it, coarse_sweeps on the last level (docs/viscous.md "Session 12").
  int coarse_direct = 1;
  long coarse_direct_max = 200;
  int min_coarse = 4;      // coarsest level has at least this many cells per axis
  // 1: an odd cell count coarsens to ceil(n / 2) where the axis ends in a
  // no-slip wall (the 3D half drum's end wall: 62 -> 31 -> 16 -> 8), the wall
  // cutting the coarse level's last cell; 0: the hierarchy stops at the
  // first odd count (docs/viscous.md "Session 8").
  int odd_coarsening = 1;
  // 1: the prolongation extrapolates across the box sides (the 3D half
  // drum's symmetry plane and end wall: +1 across the mirror, linear to zero
  // on the wall), restriction its transpose; 0: the coarse cells beyond a
  // side read 0 (u at the symmetry plane prolonged at 3/4).
  int side_transfer = 1;
  // 1: a shear stress on a box side's plane (symmetry plane, end wall) has
  // the cross difference 0 there (the plane's normal faces hold u' = 0);
  // 0: the inward fallback of the curved wall, an O(h) stress error and a
  // non-symmetric coupling of eta / h^2 all over the plane (docs/viscous.md "Session 8").
  int plane_shear = 1;
  int restart = 30;        // GMRES restart length
  // 0: GMRES, one basis (V: restart + 1 face vectors at most) and one extra
  // V-cycle per restart cycle for x = x0 + M^-1 (V y); 1: FGMRES, the bases V
  // and Z (for a preconditioner that changes between iterations).
  int flexible = 0;
  int gamma = 1;           // 1 V-cycle, 2 W-cycle
  int gamma_levels = 1 << 20;  // gamma applies below the finest gamma_levels levels only (V-cycle deeper)
  // Sweeps on the coarse levels (1 .. coarsest - 1); < 0: pre_sweeps / post_sweeps.
  int coarse_pre_sweeps = -1, coarse_post_sweeps = -1;
  int eta_coarsening = 0;  // coarse cell eta: 0 arithmetic, 1 harmonic, 2 max of the children
  int edge_mean = 1;       // edge eta: 1 arithmetic (default, docs/viscous.md), 0 harmonic
  // Local relaxation: extra symmetric sweeps, after the pre- and before the
  // post-smoothing, on the stiff faces only: those whose diagonal differs
  // from a same-family neighbour's by more than stiff_ratio (the free
  // surface's jump, the plug's edge, small cut cells). 0 = none
  // (docs/viscous.md: santos start-up 27 -> 14 cycles at most at N = 64,
  // 36 -> 15 at N = 128, with 16). 4 since session 12: with the corner and
  // edge blocks 4 take the cycle counts of 16 within 0.3 per step on the
  // santos and ding runs measured there, at 10-16 % less CPU.
  int stiff_sweeps = 4;
  Real stiff_ratio = 2;
  // Boundary relaxation: the faces closer than wall_layers h (along the grid
  // axes) to the walls in wall_band (1 drum disc, 2 box sides, 3 both) whose
  // row is viscous-dominated (diag > 10 rho_f / dt) join the stiff faces of
  // the local relaxation; 0 = none. Default: 5 h at the box sides (the 3D
  // half drum's symmetry plane and end wall, where the bed's residual stays:
  // santos 3D 64 step 2: 16 -> 14 cycles; docs/viscous.md "Session 9").
  Real wall_layers = 5;
  int wall_band = 2;
  int stiff_levels = 1;  // the finest levels that get it (coarse levels are mostly stiff faces)
  // Assembled, finest level: block Gauss-Seidel passes over the edges (2D:
  // the cell corners; 3D: the edges of all three orientations) touching a
  // stiff face, the four faces whose shear the edge carries solved together,
  // after the pre- and before the post-relaxation (needs the stiff marks, 2
  // ghost layers, no periodic side; docs/viscous.md "Cycles on the real steps").
  int corner_sweeps = 1;
  // 1: the rows are assembled once per solve on every level (viscous_stencil.hpp)
  // and every sweep, residual and apply streams them; 0: matrix-free (the
  // stencil re-derived from act / wall / eta in every row evaluation).
  int assembled = 1;
  // Initial guess: 0 = the caller's u; 1 = also try u + (dt / dt_prev) (u*_prev
  // - u_prev), the caller's guess plus the last solve's increment (the
  // predictor's increment dt (g + viscous + ...) changes slowly), and start
  // from the one with the smaller residual. Off by default: the increment is
  // solver state a checkpoint does not hold (a restart would no longer be
  // bit for bit), and the choice by residual can fall differently on 1 and
  // 2 ranks (run_outputs: 9.7e-9 against 1e-9 allowed); it saved 0.4 of
  // 10 cycles per step.
  int guess = 0;
  // 1: start from c (u - Omega x r), the multiple c of the caller's
  // deviation with the smallest residual (one apply and two dots per solve;
  // docs/viscous.md "Session 9"); 0: from the caller's u as given.
  int scaled_guess = 1;
  // 1: rank 0 prints every solve's relative residual per iteration (stderr;
  // the diagnosis of hard steps, docs/viscous.md).
  int trace = 0;
};

class ViscousSolver {
 public:
  ViscousSolver(const Decomposition& dec, const ViscousDomain& dom, ViscousOptions opt = {});

  // rho_f on the faces, eta at the cell centres of the local grid (ghosts are
  // exchanged here); coarse levels follow.
  void update(const FaceField& rho_f, const ScalarField& eta);
  // Solves in place; u is the initial guess on entry. Faces that are not
  // unknowns come back as the wall motion Omega x r; ghosts are exchanged.
  SolveStats solve(FaceField& u, const FaceField& rhs, Real dt, Real tol, int max_cycles);

  // div(2 eta D(u)) on the unknown faces (0 elsewhere), walls included.
  void viscous_force(const FaceField& u, FaceField& force);
  // ||rhs - A u|| / ||rhs|| computed afresh (for checks).
  Real relative_residual(const FaceField& u, const FaceField& rhs, Real dt);

  // Floor of theta in the cross differences on every level (0 = the exact
  // one-sided wall difference).
  void set_cross_theta_min(Real t) { for (auto& L : lv_) L.c.cross_theta_min = t; }

  int levels() const { return int(lv_.size()); }
  const Grid& grid(int l) const { return lv_[l].g; }
  const ViscousCoef& coef(int l) const { return lv_[l].c; }
  const FaceField& wall_motion() const { return urig_; }
  long unknowns() const { return unknowns_; }  // global count of unknown faces
  Real guess_scale() const { return last_guess_scale_; }  // c of the last solve's scaled guess (1 when off)
  int krylov_vectors() const { return int(V_.size() + Z_.size()); }  // face vectors of the Krylov bases held
  // The coarsest level's exact solve (ViscousOptions::coarse_direct), or null.
  const CoarseDirect* coarse_direct() const { return direct_.get(); }
  long level_unknowns(int l) const { return lv_[l].unknowns; }  // global

 private:
  struct Level {
    Grid g;
    ViscousCoef c;
    FaceField x, b, r;  // level 0: b points at the vector being preconditioned, r is rk_
    IntField stiff[3];  // faces of the local relaxation (ViscousOptions::stiff_sweeps)
    ViscousStencil st;  // assembled rows (ViscousOptions::assembled)
    View1<long> stiff_list[3][2];  // assembled: the stiff faces per family and colour
    int stiff_count[3][2] = {{0, 0}, {0, 0}, {0, 0}};
    View1<int> edge_list[3][18];  // corner_sweeps: the edges per orientation and colour
    int edge_count[3][18] = {};
    long unknowns = 0;  // global count of the level's unknown faces
    View1<Real> edge_lu[3][18];  // their 4 x 4 blocks factored in set_dt (factor_edges)
    View1<int> edge_piv[3][18];
  };
  const Decomposition& dec_;
  ViscousDomain dom_;
  ViscousOptions opt_;
  std::vector<Level> lv_;
  FaceField urig_, xk_, bk_, rk_, w_;
  View1<int> edge_all_{"viscous::edge_all", 0};  // set_dt: the edges of all colours of one orientation
  FaceField incr_;  // the last solve's increment (ViscousOptions::guess)
  Real dt_prev_ = 0;
  Real last_guess_scale_ = 1;
  Real trace_scale_ = 1;  // ||rhs|| of the solve being traced
  std::vector<FaceField> V_, Z_;
  std::shared_ptr<CoarseDirect> direct_;
  long unknowns_ = 0;
  bool updated_ = false;

  void exchange(const FaceField& x, const Grid& g) const;
  void op_residual(int l, const FaceField& x, const FaceField& b, const FaceField& r) const;
  void op_apply(int l, const FaceField& x, const FaceField& y) const;
  void sweep(int l, bool forward, bool stiff_only = false);
  void corner_pass(int l, bool forward);
  void local_relaxation(int l, bool pre, bool both = false);
  bool corners_on() const;
  void vcycle(int l);
  const FaceField& precondition(const FaceField& v);
  void set_dt(Real dt);
  Real norm(const FaceField& x) const;
  void to_deviation(const FaceField& u, const FaceField& rhs);
  Real gmres_cycle(Real tol_abs, int max_it, int& it);
  void update_solution(const std::vector<Real>& y, int j);
  Real initial_guess(Real dt);
  void scale_guess();
};

}  // namespace drum::viscous
