// Corner-block smoother of the assembled viscous rows (2D; the default,
// ViscousOptions::corner_sweeps; docs/viscous.md, "Cycles on the real steps"): the four
// faces x(i, j-1), x(i, j), y(i-1, j), y(i, j) meeting at the corner (i, j)
// are solved together. An air face next to the bed whose only viscous
// coupling is one shear edge (arithmetic edge mean) forms with its neighbour
// across that corner a pair held only by d_x v + d_y u: a near-null mode of
// the viscous part (eigenvalue ~ rho/dt against eta/h^2) that point
// Gauss-Seidel and the coarse grids leave. The block solve removes it.
// Colours: (gi mod 3, gj mod 3), so no block of a colour reads a face another
// one writes (rows reach 2 faces back and 1 forward). A corner with a face on
// two blocks is computed on both from the same (exchanged) values, as the
// seam faces of the point sweeps are, so any rank count gives the same
// iterates; reads reach two layers into the ghosts, rows and stiff marks one.
#include "core/par_for.hpp"
#include "kernels/viscous/viscous_ops.hpp"

namespace drum::viscous {

int list_corners(const Grid& g, const IntField* stiff, int colour, View1<int>& list) {
  // Corner (i, j) = lower-left corner of cell (i, j); every corner with one
  // of its faces in this block's faces(f): i, j in [lo, hi] of the cells.
  const Range3 cr = g.cells();
  const int lo0 = cr.lo[0], lo1 = cr.lo[1], nx = cr.extent(0) + 1, ny = cr.extent(1) + 1;
  const int o0 = g.offset[0] - g.ng[0], o1 = g.offset[1] - g.ng[1];
  const IntField sx = stiff[0], sy = stiff[1];
  const long n = long(nx) * ny;
  auto hit = [=] KOKKOS_FUNCTION(long l, int& i, int& j) {
    i = lo0 + int(l % nx);
    j = lo1 + int(l / nx);
    if (((i + o0) % 3 + 3 * ((j + o1) % 3)) != colour) return false;
    return sx(i, j - 1, 0) || sx(i, j, 0) || sy(i - 1, j, 0) || sy(i, j, 0);
  };
  const long count = par_scan("viscous::count_corners", n, KOKKOS_LAMBDA(const long l, long& pos, const bool) {
    int i, j;
    if (hit(l, i, j)) ++pos;
  });
  if (long(list.extent(0)) < count) list = View1<int>(list.label(), count);
  return int(par_scan("viscous::list_corners", n, KOKKOS_LAMBDA(const long l, long& pos, const bool final) {
    int i, j;
    if (!hit(l, i, j)) return;
    if (final) list(pos) = i + (j << 16);
    ++pos;
  }));
}

// Solves the 4 x 4 system M d = r in place (partial pivoting); d in r.
KOKKOS_INLINE_FUNCTION void solve4(Real M[4][4], Real r[4]) {
  for (int c = 0; c < 4; ++c) {
    int p = c;
    for (int q = c + 1; q < 4; ++q)
      if (kmath::fabs(M[q][c]) > kmath::fabs(M[p][c])) p = q;
    if (p != c) {
      for (int q = 0; q < 4; ++q) { const Real t = M[c][q]; M[c][q] = M[p][q]; M[p][q] = t; }
      const Real t = r[c]; r[c] = r[p]; r[p] = t;
    }
    if (M[c][c] == Real(0)) { r[c] = 0; continue; }
    for (int q = c + 1; q < 4; ++q) {
      const Real m = M[q][c] / M[c][c];
      for (int s = c; s < 4; ++s) M[q][s] -= m * M[c][s];
      r[q] -= m * r[c];
    }
  }
  for (int c = 3; c >= 0; --c) {
    Real v = r[c];
    for (int q = c + 1; q < 4; ++q) v -= M[c][q] * r[q];
    r[c] = M[c][c] != Real(0) ? v / M[c][c] : Real(0);
  }
}

void smooth_corners(const Grid& g, const ViscousCoef& c, const ViscousStencil& st, const FaceField& x,
                    const FaceField& b, const View1<int>& list, int count) {
  if (count <= 0) return;
  const FaceAccess xa = face_access(x);
  const View4<Real> s0 = st.s[0], s1 = st.s[1];
  const ScalarField x0 = x[0], x1 = x[1], b0 = b[0], b1 = b[1];
  const IntField a0 = c.act[0], a1 = c.act[1];
  Range3 r;
  r.lo[0] = r.lo[1] = r.lo[2] = 0;
  r.hi[0] = count;
  r.hi[1] = r.hi[2] = 1;
  (void)g;
  par_for("viscous::smooth_corners", r, KOKKOS_LAMBDA(const int n, const int, const int) {
    const int i = list(n) & 0xffff, j = list(n) >> 16;
    // members: 0 x(i, j-1), 1 x(i, j), 2 y(i-1, j), 3 y(i, j); slots of viscous_stencil.hpp
    Real res[4] = {b0(i, j - 1, 0) - stencil_row<2, 0>(s0, xa, i, j - 1, 0), b0(i, j, 0) - stencil_row<2, 0>(s0, xa, i, j, 0),
                   b1(i - 1, j, 0) - stencil_row<2, 1>(s1, xa, i - 1, j, 0), b1(i, j, 0) - stencil_row<2, 1>(s1, xa, i, j, 0)};
    Real M[4][4] = {{s0(i, j - 1, 0, 0), s0(i, j - 1, 0, 4), s0(i, j - 1, 0, 8), s0(i, j - 1, 0, 7)},
                    {s0(i, j, 0, 3), s0(i, j, 0, 0), s0(i, j, 0, 6), s0(i, j, 0, 5)},
                    {s1(i - 1, j, 0, 8), s1(i - 1, j, 0, 7), s1(i - 1, j, 0, 0), s1(i - 1, j, 0, 2)},
                    {s1(i, j, 0, 6), s1(i, j, 0, 5), s1(i, j, 0, 1), s1(i, j, 0, 0)}};
    const bool act[4] = {a0(i, j - 1, 0) != 0, a0(i, j, 0) != 0, a1(i - 1, j, 0) != 0, a1(i, j, 0) != 0};
    for (int q = 0; q < 4; ++q) if (!act[q]) res[q] = 0;
    solve4(M, res);
    if (act[0]) x0(i, j - 1, 0) += res[0];
    if (act[1]) x0(i, j, 0) += res[1];
    if (act[2]) x1(i - 1, j, 0) += res[2];
    if (act[3]) x1(i, j, 0) += res[3];
  });
}

}  // namespace drum::viscous
