// Hierarchy construction and coefficient updates of the pressure solver
// (poisson_solver.hpp); the cycles and CG live in mg_cycle.cpp.
#include "core/pressure/poisson_solver.hpp"

#include <stdexcept>
#include <string>

#include "core/par_for.hpp"
#include "core/pressure/level_fields.hpp"
#include "core/repro_sum.hpp"

namespace drum::pressure {

namespace {

// The finest level's x and b are the preconditioner's z and r (set per
// call), so it allocates neither: every fine field costs first-touch page
// faults, which dominate the setup (level_fields.hpp).
void alloc_level(LevelFields& store, MgLevel& L, bool own_xb = true) {
  for (int f = 0; f < L.g.dim; ++f) L.A.c[f] = store.face(L.g, f, "mg::c");
  L.A.dim = L.g.dim;
  L.mask = store.cell(L.g, "mg::mask");
  if (own_xb) {
    L.x = store.cell(L.g, "mg::x");
    L.b = store.cell(L.g, "mg::b");
  }
  L.r = store.cell(L.g, "mg::r");
}

Grid coarse_grid(const Grid& f, Int3 r) {
  Grid c = f;
  for (int a = 0; a < 3; ++a) {
    c.n[a] = f.n[a] / r[a];
    c.offset[a] = f.offset[a] / r[a];
    c.n_global[a] = f.n_global[a] / r[a];
    c.ng[a] = a < f.dim ? 1 : 0;
  }
  c.h = 2 * f.h;
  return c;
}

Grid root_grid(const Grid& f) {
  Grid c = f;
  c.n = f.n_global;
  c.offset = {{0, 0, 0}};
  for (int a = 0; a < 3; ++a) c.ng[a] = a < f.dim ? 1 : 0;
  return c;
}

}  // namespace

PoissonSolver::PoissonSolver(MPI_Comm comm, const Grid& local, const int nb[3][2], const PoissonMetric& metric,
                             const BoxBoundary& bc, const MgOptions& opt)
    : metric_(metric), bc_(bc), opt_(opt), store_(opt.huge_pages) {
  MPI_Comm_dup(comm, &comm_);
  for (int a = 0; a < 3; ++a)
    for (int s = 0; s < 2; ++s) nb_[a][s] = nb[a][s];
  init(local, LevelComm(comm_, nb_));
}

PoissonSolver::PoissonSolver(const Decomposition& d, const PoissonMetric& metric, const BoxBoundary& bc,
                             const MgOptions& opt)
    : metric_(metric), bc_(bc), opt_(opt), store_(opt.huge_pages) {
  for (int a = 0; a < 3; ++a) {
    const bool periodic = bc.side[a][0] == BoundaryType::periodic || bc.side[a][1] == BoundaryType::periodic;
    if (periodic != (d.periodic()[a] != 0))
      throw std::invalid_argument("PoissonSolver: periodic sides differ from the decomposition's along axis " +
                                  std::to_string(a));
    for (int s = 0; s < 2; ++s) nb_[a][s] = d.neighbour(a, s);
  }
  init(d.local_grid(), LevelComm(d));
}

void PoissonSolver::init(const Grid& local, const LevelComm& fine) {
  for (int a = 0; a < local.dim; ++a)
    if (local.ng[a] < 1) throw std::invalid_argument("PoissonSolver: the grid needs a ghost layer");
  singular_ = !bc_.any_dirichlet();
  MgLevel L0;
  L0.g = local;
  L0.comm = fine;
  alloc_level(store_, L0, false);
  levels_.push_back(L0);
  // No copy of rho (set_density uses the fine r as scratch) and no stored
  // compatibility weights (kappa * mask, recomputed where used): two fine
  // fields fewer to fault in.
  b0_ = store_.cell(local, "mg::b0");
  r0_ = store_.cell(local, "mg::r0");
  p_ = store_.cell(local, "mg::p");
  q_ = store_.cell(local, "mg::q");
  z_ = store_.cell(local, "mg::z");
  // A valid kappa ghost layer across block and periodic sides, in place: a
  // consistent metric (CutCellGeometry) already holds these values there.
  if (metric_.has_cut_cells()) levels_[0].comm.exchange(local, metric_.kappa);
  build_hierarchy();
}

PoissonSolver::~PoissonSolver() {
  if (comm_ != MPI_COMM_NULL) MPI_Comm_free(&comm_);
}

void PoissonSolver::build_hierarchy() {
  const int none[3][2] = {{MPI_PROC_NULL, MPI_PROC_NULL}, {MPI_PROC_NULL, MPI_PROC_NULL}, {MPI_PROC_NULL, MPI_PROC_NULL}};
  for (;;) {
    MgLevel& L = levels_.back();
    if (!L.comm.member()) break;
    const Grid g = L.g;
    Int3 r{{1, 1, 1}};
    bool coarsen = g.global_cells() > opt_.coarse_max_cells;
    bool any = false;
    for (int a = 0; a < g.dim; ++a)
      if (g.n_global[a] >= 4 && g.n_global[a] % 2 == 0) { r[a] = 2; any = true; }
    coarsen = coarsen && any;
    bool local_ok = true;
    for (int a = 0; a < 3; ++a) local_ok = local_ok && g.n[a] % r[a] == 0;
    const bool distributed = L.comm.size() > 1;
    if (distributed) local_ok = L.comm.min(local_ok ? 1 : 0) == 1;
    if (!coarsen && !distributed) break;
    MgLevel C;
    if (distributed && (!coarsen || !local_ok)) {  // agglomerate this level on rank 0
      const Grid root = root_grid(g);
      const int self_nb[3][2] = {{bc_.side[0][0] == BoundaryType::periodic ? 0 : MPI_PROC_NULL,
                                  bc_.side[0][1] == BoundaryType::periodic ? 0 : MPI_PROC_NULL},
                                 {bc_.side[1][0] == BoundaryType::periodic ? 0 : MPI_PROC_NULL,
                                  bc_.side[1][1] == BoundaryType::periodic ? 0 : MPI_PROC_NULL},
                                 {bc_.side[2][0] == BoundaryType::periodic ? 0 : MPI_PROC_NULL,
                                  bc_.side[2][1] == BoundaryType::periodic ? 0 : MPI_PROC_NULL}};
      L.gather_next = true;
      L.agg = Agglomeration(L.comm, g, root);
      C.g = root;
      const bool root_rank = L.comm.rank() == 0;
      C.comm = root_rank ? LevelComm(MPI_COMM_SELF, self_nb) : LevelComm(MPI_COMM_NULL, none);
      if (root_rank) alloc_level(store_, C);
    } else {
      L.ratio = r;
      if (opt_.operator_dependent) {
        for (int f = 0; f < g.dim; ++f) L.wfar[f] = store_.cell(g, "mg::wfar");
        if (opt_.transpose_restriction) L.den = store_.cell(g, "mg::den");
      }
      C.g = coarse_grid(g, r);
      C.comm = L.comm;
      alloc_level(store_, C);
    }
    levels_.push_back(C);
  }
  const MgLevel& last = levels_.back();
  if (last.comm.member()) {
    cp_ = store_.cell(last.g, "mg::coarse_p");
    cq_ = store_.cell(last.g, "mg::coarse_q");
    cz_ = store_.cell(last.g, "mg::coarse_z");
  }
}

void PoissonSolver::set_density(const ScalarField& rho) {
  MgLevel& L = levels_[0];
  // L.r is free outside the cycle; restrict_to_coarse_levels overwrites it.
  Kokkos::deep_copy(L.r, rho);
  L.comm.exchange(L.g, L.r);
  poisson::face_coefficients(L.g, metric_, bc_, L.r, opt_.harmonic_faces, L.A);
  restrict_to_coarse_levels();
}

void PoissonSolver::set_beta(const ScalarField beta[3]) {
  MgLevel& L = levels_[0];
  poisson::face_coefficients_from_beta(L.g, metric_, bc_, beta, L.A);
  restrict_to_coarse_levels();
}

mg::Transfer PoissonSolver::transfer(int l) const {
  mg::Transfer t{levels_[l].g, levels_[l + 1].g, levels_[l].ratio};
  for (int a = 0; a < 3; ++a) t.periodic[a] = bc_.side[a][0] == BoundaryType::periodic ? 1 : 0;
  return t;
}

// Couplings of level l+1 from level l (distributed or local, not gathered).
// Operator-dependent: along each refined axis the series couplings replace
// the mean, and the prolongation weights come from the same inner faces
// (T in F.r, a free scratch field outside the cycle).
void PoissonSolver::restrict_level(int l) {
  MgLevel& F = levels_[l];
  MgLevel& C = levels_[l + 1];
  const mg::Transfer t = transfer(l);
  mg::restrict_coefficients(t, F.A, C.A);
  if (!opt_.operator_dependent) return;
  for (int f = 0; f < F.g.dim; ++f) {
    if (F.wfar[f].size() == 0) F.wfar[f] = store_.cell(F.g, "mg::wfar");
    if (t.ratio[f] != 2) continue;
    mg::parent_inner_coupling(t, F.A, f, F.r);
    F.comm.exchange(F.g, F.r);
    mg::restrict_coefficients_series(t, F.A, f, F.r, C.A);
    mg::prolong_weights(t, F.A, f, F.r, F.wfar[f]);
    F.comm.exchange(F.g, F.wfar[f]);
  }
}

void PoissonSolver::restrict_to_coarse_levels() {
  for (std::size_t l = 0; l < levels_.size(); ++l) {
    MgLevel& L = levels_[l];
    if (!L.comm.member()) break;
    if (l > 0) {
      MgLevel& F = levels_[l - 1];
      if (F.gather_next) {
        for (int f = 0; f < L.g.dim; ++f) F.agg.gather(F.A.c[f], L.A.c[f], f);
      } else {
        restrict_level(int(l) - 1);
      }
    }
    poisson::active_mask(L.g, L.A, L.mask);
    L.comm.exchange(L.g, L.mask);
    if (l > 0 && opt_.operator_dependent && opt_.transpose_restriction && !levels_[l - 1].gather_next) {
      // the restriction's den needs the weights of level l - 1 and this mask
      MgLevel& F = levels_[l - 1];
      if (F.den.size() == 0) F.den = store_.cell(F.g, "mg::den");
      mg::restrict_od_den(transfer(int(l) - 1), L.mask, F.wfar, F.den);
    }
    if (l + 1 < levels_.size() && L.gather_next && !levels_[l + 1].comm.member()) {
      for (int f = 0; f < L.g.dim; ++f) L.agg.gather(L.A.c[f], ScalarField(), f);
      break;
    }
  }
  // Sum of the compatibility projection's weights, kappa on active fine cells.
  const MgLevel& L0 = levels_[0];
  const ScalarField m = L0.mask;
  if (metric_.has_cut_cells()) {
    const ScalarField k = metric_.kappa;
    weight_sum_ = repro::sum(L0.comm, "pressure::dot", L0.g.cells(),
                             KOKKOS_LAMBDA(int i, int j, int k3) { return (m(i, j, k3) * k(i, j, k3)) * m(i, j, k3); });
  } else {
    weight_sum_ = global_dot(L0.comm, L0.g, m, m);
  }
}

}  // namespace drum::pressure
