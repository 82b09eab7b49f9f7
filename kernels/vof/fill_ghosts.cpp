#include "kernels/vof/fill_ghosts.hpp"

#include "core/par_for.hpp"

namespace drum::vof {

void fill_zero_gradient(const Grid& g, const ScalarField& f, int axis, int side) {
  const int ng = g.ng[axis];
  if (ng == 0) return;
  Range3 r = g.all_cells();
  const int wall2 = side == 0 ? 2 * ng - 1 : 2 * (ng + g.n[axis]) - 1;  // twice the wall position - 1
  r.lo[axis] = side == 0 ? 0 : ng + g.n[axis];
  r.hi[axis] = side == 0 ? ng : 2 * ng + g.n[axis];
  const int ax = axis;
  par_for("vof::fill_zero_gradient", r, KOKKOS_LAMBDA(const int i, const int j, const int k) {
    const int si = ax == 0 ? wall2 - i : i, sj = ax == 1 ? wall2 - j : j, sk = ax == 2 ? wall2 - k : k;
    f(i, j, k) = f(si, sj, sk);
  });
}

}  // namespace drum::vof
