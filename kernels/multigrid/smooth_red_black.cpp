// One colour of red-black Gauss-Seidel. The x extent of the launch is
// halved: each thread owns one cell of the colour in its row, so a GPU
// wastes no lanes on the other colour and the row stays contiguous.
#include "core/par_for.hpp"
#include "kernels/multigrid/multigrid_ops.hpp"

namespace drum::mg {

void smooth_red_black(const Grid& g, const PoissonCoef& A, const ScalarField& x, const ScalarField& b, int colour) {
  const Range3 c = g.cells();
  Range3 half = c;
  half.lo[0] = 0;
  half.hi[0] = (c.extent(0) + 1) / 2;
  const int i0 = c.lo[0], i1 = c.hi[0];
  const Grid gg = g;
  par_for("mg::smooth_red_black", half, KOKKOS_LAMBDA(int ii, int j, int k) {
    const int parity = (gg.global_index(0, i0) + gg.global_index(1, j) + gg.global_index(2, k) + colour) & 1;
    const int i = i0 + 2 * ii + parity;
    if (i < i1) x(i, j, k) = poisson::gauss_seidel_at(A, x, b, i, j, k);
  });
}

}  // namespace drum::mg
