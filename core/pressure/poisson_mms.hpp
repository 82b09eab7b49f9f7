// Manufactured solution for the cut-cell variable-coefficient Poisson
// operator on the disc (2D) and on the half drum (3D, z in [0, R]: symmetry
// plane at z = 0, end wall at z = R), zero flux on every wall:
//
//   p = (cos(pi r^2/R^2) + x (1 - r^2/(3 R^2))) (1 + cos(pi z/L)/2)   (dp/dn = 0)
//   rho = 3/2 + sin(2x + y + z)/2,  beta = 1/rho,  f = div(beta grad p)
//
// R = 0.5; kappa f is the right-hand side; the error is measured against p
// after removing its kappa-weighted mean (the problem is singular).
// Used by tests/poisson and by `drum_kokkos converge poisson-mms`.
#pragma once

#include <mpi.h>

#include "core/pressure/poisson_solver.hpp"

namespace drum::pressure {

struct MmsResult {
  int n = 0;
  long open_cells = 0;
  int iterations = 0;
  double residual = 0;  // final relative residual
  double error_l1 = 0, error_l2 = 0, error_max = 0;  // sum kappa|e| h^d, sqrt(sum kappa e^2 h^d), max |e|
  double error_max_cut = 0;  // max |e| over cut cells (0 < kappa < 1)
  double wall_s = 0;
};

// Solves the MMS problem with n cells across the disc on the ranks of comm
// (blocks from MPI_Dims_create); cut: exact cut cells (else staircase).
MmsResult run_poisson_mms(int dim, int n, MPI_Comm comm, bool cut = true, const MgOptions& opt = MgOptions());

// Exact solution and source at a point (for tests).
double mms_pressure(int dim, double x, double y, double z);
double mms_source(int dim, double x, double y, double z);
double mms_density(int dim, double x, double y, double z);

}  // namespace drum::pressure
