// `drum_perf poisson`: the POISSON.md pressure benchmark with our solver,
// timed like the library drivers (setup and solve separately, x0 = 0,
// relative unpreconditioned 2-norm residual, best of `nrep` solves).
#pragma once

#include <mpi.h>

#include <string>

#include "core/pressure/drum_benchmark.hpp"
#include "core/pressure/poisson_solver.hpp"

namespace drum::perf {

struct PoissonBenchOptions {
  pressure::BenchmarkSpec spec;
  double ratio = 1230;  // rho_heavy / 1.2 (1230 means the exact 1476 / 1.2)
  double tol = 1e-8;
  int nrep = 3;
  std::string cycle = "F";
  int nu = 2;           // pre- and post-smoothing sweeps
  int post = -1;        // post-smoothing sweeps if >= 0 (V(nu, post))
  int od = 1;           // transfers: 1 operator-dependent with R = P^T, 2 the same with mean R, 0 linear
  bool krylov = true;
  int huge = 1;         // MgOptions::huge_pages
};

// Prints one result line (JSON or text) on rank 0; returns 0.
int run_poisson_benchmark(const PoissonBenchOptions& o, bool json, MPI_Comm comm);

}  // namespace drum::perf
