// Test helper: the POISSON.md drum problem solved on the ranks of a
// communicator, checked by its independent pinned-residual stencil.
#pragma once

#include <mpi.h>

#include <vector>

#include "core/fields.hpp"
#include "core/pressure/drum_benchmark.hpp"
#include "core/pressure/poisson_solver.hpp"

namespace drum::test {

struct BenchmarkSolve {
  pressure::SolveStats stats;
  pressure::BenchmarkCheck check;  // valid on rank 0
  std::vector<double> p;           // gathered on rank 0, p_pin = 0
};

inline BenchmarkSolve solve_benchmark(const pressure::BenchmarkSpec& spec, const pressure::MgOptions& opt,
                                      MPI_Comm comm) {
  int size = 1, rank = 0;
  MPI_Comm_size(comm, &size);
  MPI_Comm_rank(comm, &rank);
  (void)size;
  const pressure::Benchmark bm(spec);
  pressure::BoxBoundary bc;
  const Decomposition dec(comm, bm.global);
  const Grid& g = dec.local_grid();
  const auto metric = bm.metric(dec);
  ScalarField rho = make_cell_field(g, "t::rho"), rhs = make_cell_field(g, "t::rhs"), p = make_cell_field(g, "t::p");
  pressure::fill_benchmark_fields(bm, g, metric, rho, rhs);
  pressure::PoissonSolver solver(dec, metric, bc, opt);
  solver.set_density(rho);
  BenchmarkSolve out;
  out.stats = solver.solve(rhs, p);
  const pressure::LevelComm lc(dec);
  const pressure::Agglomeration agg(lc, g, bm.global);
  ScalarField root = rank == 0 ? make_cell_field(bm.global, "t::root") : ScalarField();
  agg.gather(p, root, -1);
  if (rank != 0) return out;
  auto r_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), root);
  const Int3 n = bm.global.n_global;
  out.p.resize(std::size_t(n[0]) * n[1] * n[2]);
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        out.p[i + std::size_t(n[0]) * (j + std::size_t(n[1]) * k)] = r_h(i + 1, j + 1, spec.dim == 3 ? k + 1 : 0);
  out.check = pressure::reference_check(bm, out.p);
  const double pin = out.p[bm.pin[0] + std::size_t(n[0]) * (bm.pin[1] + std::size_t(n[1]) * bm.pin[2])];
  for (auto& v : out.p) v -= pin;
  return out;
}

}  // namespace drum::test
