// One colour of red-black Gauss-Seidel. The x extent of the launch is
// halved: each thread owns one cell of the colour in its row, so a GPU
// wastes no lanes on the other colour and the row stays contiguous. The
// dimension is a template parameter so that the 3D kernel carries no
// per-cell test of A.dim and the 2D kernel never touches c[2].
#include "core/par_for.hpp"
#include "kernels/multigrid/multigrid_ops.hpp"

namespace drum::mg {

namespace {

template <int DIM>
void smooth_colour(const Grid& g, const PoissonCoef& A, const ScalarField& x, const ScalarField& b, int colour) {
  const Range3 c = g.cells();
  Range3 half = c;
  half.lo[0] = 0;
  half.hi[0] = (c.extent(0) + 1) / 2;
  const int i0 = c.lo[0], i1 = c.hi[0];
  const int p0 = g.global_index(0, i0) + colour - (g.ng[1] - g.offset[1]) - (g.ng[2] - g.offset[2]);
  const ScalarField cx = A.c[0], cy = A.c[1], cz = A.c[2];
  par_for("mg::smooth_red_black", half, KOKKOS_LAMBDA(int ii, int j, int k) {
    const int i = i0 + 2 * ii + ((p0 + j + k) & 1);
    if (i >= i1) return;
    const Real w = cx(i, j, k), e = cx(i + 1, j, k), s = cy(i, j, k), n = cy(i, j + 1, k);
    Real d = w + e + s + n;
    Real r = w * x(i - 1, j, k) + e * x(i + 1, j, k) + s * x(i, j - 1, k) + n * x(i, j + 1, k);
    if (DIM == 3) {
      const Real lo = cz(i, j, k), hi = cz(i, j, k + 1);
      d += lo + hi;
      r += lo * x(i, j, k - 1) + hi * x(i, j, k + 1);
    }
    x(i, j, k) = d > 0 ? (b(i, j, k) + r) / d : Real(0);  // same sums, same order as gauss_seidel_at
  });
}

// The first colour of a sweep from x = 0: the neighbours of a cell of that
// colour are all of the other colour, hence 0, so x = (b + 0) / d there and
// 0 elsewhere; b + 0 keeps the bits of the general kernel (b + r with r = +0
// exactly, also for b = -0). One pass that writes every cell: it replaces
// set_zero + the first colour's launch, x is not read, and its ghost layer
// is not needed (the next colour exchanges first).
template <int DIM>
void smooth_zero(const Grid& g, const PoissonCoef& A, const ScalarField& x, const ScalarField& b, int colour) {
  const int i0 = g.cells().lo[0];
  const int q0 = g.global_index(0, i0) + colour - (g.ng[1] - g.offset[1]) - (g.ng[2] - g.offset[2]);
  const ScalarField cx = A.c[0], cy = A.c[1], cz = A.c[2];
  par_for("mg::smooth_red_black_zero", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) {
    // smooth_colour updates i = i0 + 2 ii + ((p0 + j + k) & 1): this cell iff the parities agree
    if (((i - i0 + q0 + j + k) & 1) != 0) {
      x(i, j, k) = 0;
      return;
    }
    Real d = cx(i, j, k) + cx(i + 1, j, k) + cy(i, j, k) + cy(i, j + 1, k);
    if (DIM == 3) d += cz(i, j, k) + cz(i, j, k + 1);
    x(i, j, k) = d > 0 ? (b(i, j, k) + Real(0)) / d : Real(0);
  });
}

}  // namespace

void smooth_red_black_zero(const Grid& g, const PoissonCoef& A, const ScalarField& x, const ScalarField& b,
                           int colour) {
  if (A.dim == 3)
    smooth_zero<3>(g, A, x, b, colour);
  else
    smooth_zero<2>(g, A, x, b, colour);
}

void smooth_red_black(const Grid& g, const PoissonCoef& A, const ScalarField& x, const ScalarField& b, int colour) {
  if (A.dim == 3)
    smooth_colour<3>(g, A, x, b, colour);
  else
    smooth_colour<2>(g, A, x, b, colour);
}

}  // namespace drum::mg
