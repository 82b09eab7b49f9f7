// Helpers shared by the decomposition, halo and gather tests: a field value
// that names its global position, and where a storage index of a block lies
// in the global grid (wrapped across periodic axes).
#pragma once

#include <mpi.h>

#include "core/decomposition.hpp"

namespace drum::test {

// Marks ghosts that lie outside the global box along a non-periodic axis:
// exchange must leave them alone.
constexpr Real kSentinel = -7.0;

// Unique, exactly representable value of global position (gi, gj, gk) of a
// field of this centring.
inline Real position_value(int centring, long gi, long gj, long gk) {
  return 1.0 + Real(gi) + 1000.0 * Real(gj) + 1.0e6 * Real(gk) + 1.0e9 * Real(centring + 1);
}

// Global position of storage index idx of a block field (centring -1 or a
// face family), wrapped across periodic axes (global face N is face 0).
// False if it lies outside the box along a non-periodic axis.
inline bool global_position(const Grid& g, Int3 periodic, int centring, const int idx[3], long gp[3]) {
  for (int a = 0; a < 3; ++a) {
    long x = g.global_index(a, idx[a]);
    const long n = g.n_global[a], extent = n + (centring == a ? 1 : 0);
    if (x < 0 || x >= extent) {
      if (!periodic[a]) return false;
      x = ((x % n) + n) % n;
    }
    gp[a] = x;
  }
  return true;
}

// Sum of an int over a communicator (failure counts of all ranks).
inline long comm_sum(MPI_Comm comm, long v) {
  long r = 0;
  MPI_Allreduce(&v, &r, 1, MPI_LONG, MPI_SUM, comm);
  return r;
}

}  // namespace drum::test
