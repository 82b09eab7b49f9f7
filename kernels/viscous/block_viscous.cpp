// Edge-block smoother of the assembled viscous rows (the default,
// ViscousOptions::corner_sweeps; docs/viscous.md, "Cycles on the real steps"):
// at an edge parallel to axis e (2D: the cell corner, e = 2) with a, b the
// other two axes (a < b), the four faces a(q - e_b), a(q), b(q - e_a), b(q)
// that the shear s_ab = eta_e (d_b u_a + d_a u_b) on that edge couples are
// solved together. An air face next to the bed whose only viscous coupling
// is one shear edge (arithmetic edge mean) forms with its neighbour across
// that edge a pair held only by d_b u_a + d_a u_b: a near-null mode of the
// viscous part (eigenvalue ~ rho/dt against eta/h^2) that point
// Gauss-Seidel and the coarse grids leave. The block solve removes it.
// Colours: (ga mod 3) + 3 (gb mod 3) [+ 9 (ge mod 2) in 3D], global indices.
// A row of a or b reaches 2 faces back and 1 forward in the a-b plane, and
// along e only its own family's faces at +-1 (the cross terms have no e
// offset), so no block of a colour reads a face another one writes. An
// edge with a face on two blocks (a seam in the a-b plane) is computed on
// both from the same (exchanged) values, as the seam faces of the point
// sweeps are; along e every edge lies on one block. Any rank count gives
// the same iterates; reads reach two layers into the ghosts of a and b,
// rows and stiff marks one.
#include <stdexcept>
#include <string>

#include "core/par_for.hpp"
#include "kernels/viscous/viscous_ops.hpp"

namespace drum::viscous {

namespace {

// An edge's storage index packed in one int: `bits` per axis for i and j
// (15 in 2D, where k = 0: blocks up to 32767 cells per axis; 10 in 3D, k
// above them: 1023 x 1023 x 2047).
constexpr int edge_bits(int dim) { return dim == 3 ? 10 : 15; }

// Edge box of orientation e: a, b from the lower cell index to one past the
// upper one (every edge with a face of this block), e over the cells.
void edge_box(const Grid& g, int e, int lo[3], int n[3]) {
  const Range3 cr = g.cells();
  for (int ax = 0; ax < 3; ++ax) {
    lo[ax] = cr.lo[ax];
    n[ax] = cr.extent(ax) + (ax != e && ax < g.dim ? 1 : 0);
  }
}

// The 4 x 4 system of a block is fixed within a solve (the rows change only
// in set_dt), so it is eliminated once (factor_k) and every pass replays the
// right-hand side's row operations (replay4): the same operations in the
// same order as one elimination of M and r together, hence the same bits.

// Eliminates M in place (partial pivoting) as the joint elimination of M and
// r did: afterwards M[c][q] (q >= c) holds the reduced rows, M[q][c] (q > c)
// the multiplier of row q at column c (0 where the pivot was 0), and piv
// column c's pivot row in bits 2c, 2c + 1. Only columns >= c are swapped,
// so each multiplier stays where it was formed (the replay uses the rows
// in that order).
KOKKOS_INLINE_FUNCTION int factor4(Real M[4][4]) {
  int piv = 0;
  for (int c = 0; c < 4; ++c) {
    int p = c;
    for (int q = c + 1; q < 4; ++q)
      if (kmath::fabs(M[q][c]) > kmath::fabs(M[p][c])) p = q;
    piv |= p << (2 * c);
    if (p != c)
      for (int q = c; q < 4; ++q) { const Real t = M[c][q]; M[c][q] = M[p][q]; M[p][q] = t; }
    if (M[c][c] == Real(0)) {
      for (int q = c + 1; q < 4; ++q) M[q][c] = 0;
      continue;
    }
    for (int q = c + 1; q < 4; ++q) {
      const Real m = M[q][c] / M[c][c];
      for (int s = c + 1; s < 4; ++s) M[q][s] -= m * M[c][s];
      M[q][c] = m;
    }
  }
  return piv;
}

// Solves with the factors of factor4; d in r. F(q, s) reads entry (q, s).
template <class F>
KOKKOS_INLINE_FUNCTION void replay4(const F& M, int piv, Real r[4]) {
  for (int c = 0; c < 4; ++c) {
    const int p = (piv >> (2 * c)) & 3;
    if (p != c) { const Real t = r[c]; r[c] = r[p]; r[p] = t; }
    if (M(c, c) == Real(0)) { r[c] = 0; continue; }
    for (int q = c + 1; q < 4; ++q) r[q] -= M(q, c) * r[c];
  }
  for (int c = 3; c >= 0; --c) {
    Real v = r[c];
    for (int q = c + 1; q < 4; ++q) v -= M(c, q) * r[q];
    r[c] = M(c, c) != Real(0) ? v / M(c, c) : Real(0);
  }
}

// Orientation E's axes and slots. Members: 0 a(q - e_b), 1 a(q), 2 b(q - e_a),
// 3 b(q); slots of viscous_stencil.hpp (row of a: the b faces at p, p - e_a,
// p + e_b, p + e_b - e_a from base_ab; row of b: the a faces at p, p - e_b,
// p + e_a, p + e_a - e_b from base_ba).
template <int D, int E>
struct EdgeAxes {
  static constexpr int A = E == 0 ? 1 : 0, B = E == 2 ? 1 : 2;
  static constexpr int ai = A == 0, aj = A == 1, ak = A == 2, bi = B == 0, bj = B == 1, bk = B == 2;
  static constexpr int sab = 2 * D + 1 + 4 * (B - 1), sba = 2 * D + 1 + 4 * A;
};

// The colour of an edge of orientation e at storage (i, j, k): (ga mod 3) +
// 3 (gb mod 3) [+ 9 (ge mod 2) in 3D], global indices, a < b the other axes.
struct EdgeColour {
  int ea, eb, ee, oa, ob, oe, ne;
  EdgeColour(const Grid& g, int e)
      : ea(e == 0 ? 1 : 0), eb(e == 2 ? 1 : 2), ee(e), oa(g.offset[ea] - g.ng[ea]), ob(g.offset[eb] - g.ng[eb]),
        oe(e < g.dim ? g.offset[e] - g.ng[e] : 0), ne(g.dim == 3 ? 2 : 1) {}  // 2D: one edge along e, no e colour
  KOKKOS_INLINE_FUNCTION int operator()(int i, int j, int k) const {
    const int q[3] = {i, j, k};
    return (q[ea] + oa) % 3 + 3 * ((q[eb] + ob) % 3) + 9 * ((q[ee] + oe) % ne);
  }
};

KOKKOS_INLINE_FUNCTION void unpack_edge(int d, int code, int& i, int& j, int& k) {
  const int sh = edge_bits(d), mask = (1 << sh) - 1;
  i = code & mask;
  j = (code >> sh) & mask;
  k = code >> (2 * sh);
}

// The blocks of the first count edges of list, factored: entry (q, s) of
// edge n at lu(n + count (4 q + s)) (consecutive edges adjacent per entry).
template <int D, int E>
void factor_edges_k(const ViscousStencil& st, const View1<int>& list, int count, const View1<Real>& lu,
                    const View1<int>& piv) {
  using X = EdgeAxes<D, E>;
  const View4<Real> sa = st.s[X::A], sb = st.s[X::B];
  par_for("viscous::factor_edges", range_1d(count), KOKKOS_LAMBDA(const int n, const int, const int) {
    constexpr int A = X::A, B = X::B, sab = X::sab, sba = X::sba;
    int i, j, k;
    unpack_edge(D, list(n), i, j, k);
    const int i0 = i - X::bi, j0 = j - X::bj, k0 = k - X::bk;  // q - e_b
    const int i2 = i - X::ai, j2 = j - X::aj, k2 = k - X::ak;  // q - e_a
    Real M[4][4] = {
        {sa(i0, j0, k0, 0), sa(i0, j0, k0, 2 + 2 * B), sa(i0, j0, k0, sab + 3), sa(i0, j0, k0, sab + 2)},
        {sa(i, j, k, 1 + 2 * B), sa(i, j, k, 0), sa(i, j, k, sab + 1), sa(i, j, k, sab)},
        {sb(i2, j2, k2, sba + 3), sb(i2, j2, k2, sba + 2), sb(i2, j2, k2, 0), sb(i2, j2, k2, 2 + 2 * A)},
        {sb(i, j, k, sba + 1), sb(i, j, k, sba), sb(i, j, k, 1 + 2 * A), sb(i, j, k, 0)}};
    piv(n) = factor4(M);
    for (int q = 0; q < 4; ++q)
      for (int s = 0; s < 4; ++s) lu(n + count * (4 * q + s)) = M[q][s];
  });
}

// One block update per listed edge of orientation E, with the factors of
// factor_edges_k.
template <int D, int E>
void smooth_edges_k(const ViscousCoef& c, const ViscousStencil& st, const FaceField& x, const FaceField& b,
                    const View1<int>& list, int count, const View1<Real>& lu, const View1<int>& piv) {
  using X = EdgeAxes<D, E>;
  constexpr int A = X::A, B = X::B;
  const FaceAccess xa = face_access(x);
  const FlatRows<D, A> ra(st.s[A], xa);  // the rows as the point sweeps read them (viscous_stencil.hpp)
  const FlatRows<D, B> rb(st.s[B], xa);
  const ScalarField xa_ = x[A], xb_ = x[B], ba = b[A], bb = b[B];
  const IntField aa = c.act[A], ab = c.act[B];
  par_for("viscous::smooth_edges", range_1d(count), KOKKOS_LAMBDA(const int n, const int, const int) {
    int i, j, k;
    unpack_edge(D, list(n), i, j, k);
    const int i0 = i - X::bi, j0 = j - X::bj, k0 = k - X::bk;  // q - e_b
    const int i2 = i - X::ai, j2 = j - X::aj, k2 = k - X::ak;  // q - e_a
    Real res[4] = {ba(i0, j0, k0) - ra.row(ra.index(A, i0, j0, k0), i0, j0, k0),
                   ba(i, j, k) - ra.row(ra.index(A, i, j, k), i, j, k),
                   bb(i2, j2, k2) - rb.row(rb.index(B, i2, j2, k2), i2, j2, k2),
                   bb(i, j, k) - rb.row(rb.index(B, i, j, k), i, j, k)};
    const bool act[4] = {aa(i0, j0, k0) != 0, aa(i, j, k) != 0, ab(i2, j2, k2) != 0, ab(i, j, k) != 0};
    for (int q = 0; q < 4; ++q) if (!act[q]) res[q] = 0;
    replay4([&](int q, int s) { return lu(n + count * (4 * q + s)); }, piv(n), res);
    if (act[0]) xa_(i0, j0, k0) += res[0];
    if (act[1]) xa_(i, j, k) += res[1];
    if (act[2]) xb_(i2, j2, k2) += res[2];
    if (act[3]) xb_(i, j, k) += res[3];
  });
}

}  // namespace

int edge_colours(int dim) { return dim == 3 ? 18 : 9; }

int list_edges(const Grid& g, const IntField* stiff, int e, int colour, View1<int>& list) {
  if (e < 0 || e > 2 || (g.dim == 2 && e != 2)) throw std::invalid_argument("viscous: edge orientation out of range");
  int lo[3], n[3];
  edge_box(g, e, lo, n);
  const int sh = edge_bits(g.dim);
  for (int ax = 0; ax < g.dim; ++ax) {
    const int most = ax < 2 ? (1 << sh) - 1 : (1 << (31 - 2 * sh)) - 1;
    if (lo[ax] + n[ax] + 1 > most)
      throw std::invalid_argument("viscous: block too large for the edge list (" + std::to_string(most) +
                                  " cells along axis " + std::to_string(ax) + " on one rank)");
  }
  const EdgeColour colour_of(g, e);
  const int a = colour_of.ea, b = colour_of.eb;
  const int lo0 = lo[0], lo1 = lo[1], lo2 = lo[2], n0 = n[0], n1 = n[1];
  const int ai = a == 0, aj = a == 1, ak = a == 2, bi = b == 0, bj = b == 1, bk = b == 2;
  const IntField sa = stiff[a], sb = stiff[b];
  const long total = long(n[0]) * n[1] * n[2];
  auto hit = [=] KOKKOS_FUNCTION(long l, int& i, int& j, int& k) {
    i = lo0 + int(l % n0);
    j = lo1 + int((l / n0) % n1);
    k = lo2 + int(l / (long(n0) * n1));
    if (colour >= 0 && colour_of(i, j, k) != colour) return false;
    return sa(i - bi, j - bj, k - bk) || sa(i, j, k) || sb(i - ai, j - aj, k - ak) || sb(i, j, k);
  };
  const long count = par_scan("viscous::count_edges", total, KOKKOS_LAMBDA(const long l, long& pos, const bool) {
    int i, j, k;
    if (hit(l, i, j, k)) ++pos;
  });
  if (long(list.extent(0)) < count) list = View1<int>(list.label(), count);
  return int(par_scan("viscous::list_edges", total, KOKKOS_LAMBDA(const long l, long& pos, const bool final) {
    int i, j, k;
    if (!hit(l, i, j, k)) return;
    if (final) list(pos) = i + (j << sh) + (k << (2 * sh));
    ++pos;
  }));
}

int pick_edges(const Grid& g, int e, int colour, const View1<int>& all, int n_all, View1<int>& list) {
  if (e < 0 || e > 2 || (g.dim == 2 && e != 2)) throw std::invalid_argument("viscous: edge orientation out of range");
  const EdgeColour colour_of(g, e);
  const int d = g.dim;
  auto hit = [=] KOKKOS_FUNCTION(long l) {
    int i, j, k;
    unpack_edge(d, all(l), i, j, k);
    return colour_of(i, j, k) == colour;
  };
  const long count = par_scan("viscous::count_edges", n_all, KOKKOS_LAMBDA(const long l, long& pos, const bool) {
    if (hit(l)) ++pos;
  });
  if (long(list.extent(0)) < count) list = View1<int>(list.label(), count);
  return int(par_scan("viscous::pick_edges", n_all, KOKKOS_LAMBDA(const long l, long& pos, const bool final) {
    if (!hit(l)) return;
    if (final) list(pos) = all(l);
    ++pos;
  }));
}

void factor_edges(const Grid& g, const ViscousStencil& st, int e, const View1<int>& list, int count,
                  View1<Real>& lu, View1<int>& piv) {
  if (count <= 0) return;
  if (long(lu.extent(0)) < 16L * count) lu = View1<Real>("viscous::edge_lu", 16L * count);
  if (long(piv.extent(0)) < count) piv = View1<int>("viscous::edge_piv", count);
  if (g.dim == 2 && e == 2) factor_edges_k<2, 2>(st, list, count, lu, piv);
  else if (g.dim == 3 && e == 0) factor_edges_k<3, 0>(st, list, count, lu, piv);
  else if (g.dim == 3 && e == 1) factor_edges_k<3, 1>(st, list, count, lu, piv);
  else if (g.dim == 3 && e == 2) factor_edges_k<3, 2>(st, list, count, lu, piv);
  else throw std::invalid_argument("viscous: edge orientation out of range");
}

void smooth_edges(const Grid& g, const ViscousCoef& c, const ViscousStencil& st, const FaceField& x,
                  const FaceField& b, int e, const View1<int>& list, int count, const View1<Real>& lu,
                  const View1<int>& piv) {
  if (count <= 0) return;
  if (long(lu.extent(0)) < 16L * count || long(piv.extent(0)) < count)
    throw std::invalid_argument("viscous: edge factors shorter than the list");
  if (g.dim == 2 && e == 2) smooth_edges_k<2, 2>(c, st, x, b, list, count, lu, piv);
  else if (g.dim == 3 && e == 0) smooth_edges_k<3, 0>(c, st, x, b, list, count, lu, piv);
  else if (g.dim == 3 && e == 1) smooth_edges_k<3, 1>(c, st, x, b, list, count, lu, piv);
  else if (g.dim == 3 && e == 2) smooth_edges_k<3, 2>(c, st, x, b, list, count, lu, piv);
  else throw std::invalid_argument("viscous: edge orientation out of range");
}

void smooth_edges(const Grid& g, const ViscousCoef& c, const ViscousStencil& st, const FaceField& x,
                  const FaceField& b, int e, const View1<int>& list, int count) {
  View1<Real> lu("viscous::edge_lu", 0);
  View1<int> piv("viscous::edge_piv", 0);
  factor_edges(g, st, e, list, count, lu, piv);
  smooth_edges(g, c, st, x, b, e, list, count, lu, piv);
}

}  // namespace drum::viscous
