// Pressure Poisson solve  div(beta grad p) = rhs,  beta_f = a_f / rho_f,  on
// the cut-cell grid (DESIGN.md §2 step 5) by geometric multigrid used as the
// preconditioner of flexible CG (Notay 2000), or as a stationary cycle.
//
//   hierarchy   built once per geometry: coarse block = fine block / 2 per
//               axis while the global extent stays even and >= 4 (axes stop
//               independently: semi-coarsening), agglomerated onto rank 0
//               when a block cannot halve any more or the grid is small;
//               the sequence of global grids never depends on the rank count.
//   couplings   set_density() rebuilds c_f on the finest level and restricts
//               them to every level (apertures coarsened with them): along
//               a refined axis the series combination of the fine faces
//               between the two coarse centres, rows across it in parallel
//               (operator-dependent, the default; or the mean / r^2).
//   transfers   prolongation weights from the same resistances (a child cut
//               off by the weak face of a density jump follows its far
//               parent), restriction = their transpose / prod r, so the
//               cycle is a symmetric preconditioner (tests/multigrid).
//   smoother    red-black Gauss-Seidel (global parity), V, W or F cycles,
//               coarsest level by Jacobi-CG to 1e-10.
//   null space  with no Dirichlet side the problem is singular: the right-
//               hand side is made compatible (kappa-weighted mean removed,
//               POISSON.md §5), CG keeps the search space free of constants,
//               and the result has zero mean over active cells; the caller
//               sets the physical gauge (shift_to_zero_mean on air cells).
#pragma once

#include <mpi.h>

#include <memory>
#include <vector>

#include "core/pressure/level_comm.hpp"
#include "core/pressure/level_fields.hpp"
#include "kernels/multigrid/multigrid_ops.hpp"
#include "kernels/poisson/poisson_ops.hpp"

namespace drum::pressure {

using poisson::BoundaryType;
using poisson::BoxBoundary;
using poisson::PoissonCoef;
using poisson::PoissonMetric;

enum class CycleType { V, W, F };

struct MgOptions {
  CycleType cycle = CycleType::F;
  int pre_smooth = 2, post_smooth = 2;
  long coarse_max_cells = 64;  // stop coarsening at or below this many global cells
  bool krylov = true;          // MG-preconditioned CG; false: stationary cycles
  Real tol = 1e-8;             // relative 2-norm residual ||b - A p|| / ||b||
  int max_iterations = 200;
  bool harmonic_faces = false;  // face density: arithmetic (default) or harmonic mean
  // Operator-dependent transfers (series coarse couplings along the face
  // normal, prolongation weights from the same resistances); false: the
  // rediscretised couplings (mean of the sub-faces / r^2) and linear weights,
  // whose iterations creep up with N at a density jump (tests/multigrid).
  // Off by default: with it the stability_ci case ratio=10000 (24 cells)
  // stops at step 266 with a diverged Poisson solve (docs/multigrid.md).
  bool operator_dependent = false;
  // With operator_dependent: restriction = the prolongation's transpose
  // (symmetric preconditioner); false: mean of the children.
  bool transpose_restriction = true;
  // Hierarchy fields on transparent huge pages (core/pressure/level_fields.hpp):
  // the same numbers, fewer first-touch page faults in the setup (read at
  // construction only).
  bool huge_pages = true;
};

struct SolveStats {
  int iterations = 0;
  Real initial_residual = 0;  // relative, of the initial guess
  Real final_residual = 0;    // relative, recomputed b - A p at the end
  Real rhs_norm = 0;
  Real compatibility = 0;     // kappa-weighted mean removed from rhs (singular case)
  bool converged = false;
};

struct MgLevel {
  Grid g;
  PoissonCoef A;
  ScalarField mask, x, b, r;
  LevelComm comm;
  Int3 ratio{{1, 1, 1}};     // coarsening ratio to the next level
  bool gather_next = false;  // the next level is this one agglomerated on rank 0
  Agglomeration agg;
  ScalarField wfar[3];       // operator-dependent prolongation weights from the next level
  ScalarField den;           // their renormalisation over active parents (transpose restriction)
};

// sum a b over the interior cells of all ranks of c, the same bits on any
// rank count (repro::sum; every global sum of this solver goes through it).
Real global_dot(const LevelComm& c, const Grid& g, const ScalarField& a, const ScalarField& b);
// The same bits, for a caller whose kernel already reduced max |a b| locally.
Real global_dot(const LevelComm& c, const Grid& g, const ScalarField& a, const ScalarField& b,
                const repro::MaxAbs<1>& local_max);

class PoissonSolver {
 public:
  // The block of d (any ghost depth >= 1); distributed levels exchange through
  // d, which must outlive the solver. metric: cut-cell kappa and apertures on
  // d.local_grid() (empty: box), e.g. poisson_metric(CutCellGeometry); the
  // solver fills kappa's ghost layer from the neighbours in place.
  PoissonSolver(const Decomposition& d, const PoissonMetric& metric, const BoxBoundary& bc,
                const MgOptions& opt = MgOptions());
  // A stand-alone block: local with neighbour ranks nb in comm (tests, one rank).
  PoissonSolver(MPI_Comm comm, const Grid& local, const int nb[3][2], const PoissonMetric& metric,
                const BoxBoundary& bc, const MgOptions& opt = MgOptions());
  ~PoissonSolver();
  PoissonSolver(const PoissonSolver&) = delete;
  PoissonSolver& operator=(const PoissonSolver&) = delete;

  // New couplings from cell densities (ghost layer need not be valid).
  void set_density(const ScalarField& rho);
  // New couplings from face coefficients beta_f = 1/rho_f.
  void set_beta(const ScalarField beta[3]);

  // Solves L p = rhs (rhs per full-cell volume, e.g. div u*/dt with the
  // apertures); p holds the initial guess on entry.
  SolveStats solve(const ScalarField& rhs, const ScalarField& p);

  // p -= sum(w p)/sum(w) over active cells (the gauge: w = air volume).
  void shift_to_zero_mean(const ScalarField& p, const ScalarField& w) const;
  // ||rhs - L p||_2 over active cells (global), for checks.
  Real residual_norm(const ScalarField& rhs, const ScalarField& p);

  bool singular() const { return singular_; }
  int levels() const { return int(levels_.size()); }
  const MgLevel& level(int l) const { return levels_[l]; }
  const MgOptions& options() const { return opt_; }
  void set_options(const MgOptions& o) { opt_ = o; }
  // Applies one multigrid cycle z = M r on the finest level (z zeroed first).
  void precondition(const ScalarField& r, const ScalarField& z);

 private:
  void init(const Grid& local, const LevelComm& fine);
  void build_hierarchy();
  void restrict_to_coarse_levels();
  void restrict_level(int l);
  mg::Transfer transfer(int l) const;
  void cycle(int l, CycleType type, bool x_zero);
  void smooth(int l, int sweeps, bool forward, bool x_zero);
  void coarse_solve(int l);
  Real masked_mean(int l, const ScalarField& v) const;
  int solve_cg(const ScalarField& x, const ScalarField& r, Real bnorm);

  MPI_Comm comm_ = MPI_COMM_NULL;
  int nb_[3][2];
  PoissonMetric metric_;
  BoxBoundary bc_;
  MgOptions opt_;
  LevelFields store_;  // owns every field below and in levels_
  bool singular_ = true;
  std::vector<MgLevel> levels_;
  ScalarField b0_, r0_, p_, q_, z_;
  ScalarField cp_, cq_, cz_;  // coarsest-level CG vectors
  Real weight_sum_ = 0;       // sum of kappa over active cells (the compatibility weights)
};

}  // namespace drum::pressure
