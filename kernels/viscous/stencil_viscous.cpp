// Launches on the assembled viscous rows (viscous_stencil.hpp): assembly,
// apply, residual and the red-black Gauss-Seidel colour sweep. The kernels
// are instantiated per (dim, family) so that every slot offset is a
// compile-time constant: a row is then 2 NS loads and NS fused multiply-adds.

#include <stdexcept>

#include "core/par_for.hpp"
#include "kernels/viscous/viscous_ops.hpp"

namespace drum::viscous {

namespace {

// Storage indices (i, j, k) of a listed face in one long (21 bits each): the
// list sweep recovers them with shifts, not divisions.
KOKKOS_FORCEINLINE_FUNCTION long pack_face(int i, int j, int k) { return long(i) | (long(j) << 21) | (long(k) << 42); }
KOKKOS_FORCEINLINE_FUNCTION void unpack_face(long p, int& i, int& j, int& k) {
  i = int(p & 0x1fffff);
  j = int((p >> 21) & 0x1fffff);
  k = int(p >> 42);
}

// The storage of u and of v index alike (the flat kernels index both with one L).
void check_layout(const ScalarField& u, const ScalarField& v) {
  if (u.stride(0) != 1 || u.stride(1) != v.stride(1) || u.stride(2) != v.stride(2) || u.extent(2) != v.extent(2))
    throw std::logic_error("viscous: face fields of one family with different layouts");
}
void check_layout(const IntField& u, const ScalarField& v) {
  if (u.stride(0) != 1 || u.stride(1) != v.stride(1) || u.stride(2) != v.stride(2) || u.extent(2) != v.extent(2))
    throw std::logic_error("viscous: face fields of one family with different layouts");
}

// Calls K<D, F>::run(args...) for the runtime (dim, f).
template <template <int, int> class K, class... Args>
void dispatch(int dim, int f, Args&&... args) {
  if (dim == 2) {
    if (f == 0) K<2, 0>::run(args...);
    else K<2, 1>::run(args...);
  } else {
    if (f == 0) K<3, 0>::run(args...);
    else if (f == 1) K<3, 1>::run(args...);
    else K<3, 2>::run(args...);
  }
}

template <int D, int F>
struct ApplyK {
  static void run(const Grid& g, const ViscousStencil& st, const FaceField& x, const FaceField& y) {
    const FlatRows<D, F> a(st.s[F], face_access(x));
    Real* const yf = y[F].data();
    check_layout(y[F], x[F]);
    par_for("viscous::apply_stencil", g.faces(F), KOKKOS_LAMBDA(const int i, const int j, const int k) {
      const long L = a.index(F, i, j, k);
      yf[L] = a.row(L, i, j, k);
    });
  }
};

template <int D, int F>
struct ResidualK {
  static void run(const Grid& g, const ViscousCoef& c, const ViscousStencil& st, const FaceField& x,
                  const FaceField& b, const FaceField& r) {
    const FlatRows<D, F> a(st.s[F], face_access(x));
    const Real* const bf = b[F].data();
    Real* const rf = r[F].data();
    const int* const act = c.act[F].data();
    check_layout(b[F], x[F]);
    check_layout(r[F], x[F]);
    check_layout(c.act[F], x[F]);
    par_for("viscous::residual_stencil", g.faces(F), KOKKOS_LAMBDA(const int i, const int j, const int k) {
      const long L = a.index(F, i, j, k);
      rf[L] = act[L] ? bf[L] - a.row(L, i, j, k) : Real(0);
    });
  }
};

// One Gauss-Seidel update of x at a face, on raw pointers: the colour sweep
// and the list sweep differ only in which faces they visit.
template <int D, int F>
struct GsUpdate {
  FlatRows<D, F> a;
  Real* x;
  const Real* b;
  const Real* d;
  GsUpdate(const ViscousCoef& c, const ViscousStencil& st, const FaceField& xv, const FaceField& bv)
      : a(st.s[F], face_access(xv)), x(xv[F].data()), b(bv[F].data()), d(c.inv_diag[F].data()) {
    check_layout(bv[F], xv[F]);
    check_layout(c.inv_diag[F], xv[F]);
  }
  KOKKOS_FORCEINLINE_FUNCTION void operator()(int i, int j, int k) const {
    const long L = a.index(F, i, j, k);
    x[L] += (b[L] - a.row(L, i, j, k)) * d[L];
  }
};

// One colour over half the x extent: i runs over the faces of that colour
// only (no skipped iterations); inactive faces have inv_diag = 0.
template <int D, int F>
struct SmoothK {
  static void run(const Grid& g, const ViscousCoef& c, const ViscousStencil& st, const FaceField& x,
                  const FaceField& b, int colour, const IntField& mask, bool masked) {
    const GsUpdate<D, F> gs(c, st, x, b);
    const Range3 fr = g.faces(F);
    Range3 r = fr;
    r.lo[0] = 0;
    r.hi[0] = (fr.hi[0] - fr.lo[0] + 1) / 2;
    const int lo0 = fr.lo[0], hi0 = fr.hi[0];
    const int par = colour + lo0 + g.offset[0] - g.ng[0] + g.offset[1] - g.ng[1] + g.offset[2] - g.ng[2];
    par_for(masked ? "viscous::smooth_stiff" : "viscous::smooth_stencil", r, KOKKOS_LAMBDA(const int ii, const int j, const int k) {
      const int i = lo0 + ((par + j + k) & 1) + 2 * ii;
      if (i >= hi0) return;
      if (masked && !mask(i, j, k)) return;
      gs(i, j, k);
    });
  }
};

template <int D, int F>
struct AssembleK {
  static void run(const Grid& g, const ViscousCoef& c, const ViscousStencil& st, int grow) {
    const View4<Real> s = st.s[F];
    const ScalarField d = c.inv_diag[F];
    const IntField act = c.act[F];
    constexpr int ns = stencil_slots(D);
    const Range3 r = g.faces(F).grown(grow, {{1, 1, D == 3 ? 1 : 0}});
    par_for("viscous::assemble_stencil", r, KOKKOS_LAMBDA(const int i, const int j, const int k) {
      Real S[ns];
      if (act(i, j, k)) {
        assemble_row(c, F, i, j, k, S);
      } else {
        for (int n = 0; n < ns; ++n) S[n] = 0;
        S[0] = 1;
      }
      for (int n = 0; n < ns; ++n) s(i, j, k, n) = S[n];
      d(i, j, k) = act(i, j, k) && S[0] > 0 ? Real(1) / S[0] : Real(0);
    });
  }
};

// The faces of one colour of a list (list_faces), in list order.
template <int D, int F>
struct SmoothListK {
  static void run(const Grid&, const ViscousCoef& c, const ViscousStencil& st, const FaceField& x,
                  const FaceField& b, const View1<long>& list, int count) {
    const GsUpdate<D, F> gs(c, st, x, b);
    par_for("viscous::smooth_list", range_1d(count), KOKKOS_LAMBDA(const int n, const int, const int) {
      int i, j, k;
      unpack_face(list(n), i, j, k);
      gs(i, j, k);
    });
  }
};

}  // namespace

int list_faces(const Grid& g, int f, int colour, const IntField& mask, View1<long>& list) {
  const Range3 fr = g.faces(f);
  const int lo0 = fr.lo[0], lo1 = fr.lo[1], lo2 = fr.lo[2], nx = fr.extent(0), ny = fr.extent(1);
  const int par = g.offset[0] - g.ng[0] + g.offset[1] - g.ng[1] + g.offset[2] - g.ng[2];
  const long n = fr.size();
  for (int a = 0; a < 3; ++a)
    if (g.face_extent(f, a) >= (1 << 21)) throw std::length_error("viscous::list_faces: axis too long to pack");
  // Count first: the list grows to the most faces seen so far (stiff faces
  // are a thin layer; a list as long as the faces was 24 B per 3D cell).
  const long count = par_scan("viscous::count_faces", n, KOKKOS_LAMBDA(const long l, long& pos, const bool) {
    const int i = lo0 + int(l % nx), j = lo1 + int((l / nx) % ny), k = lo2 + int(l / (long(nx) * ny));
    if (((i + j + k + par) & 1) == colour && mask(i, j, k)) ++pos;
  });
  if (long(list.extent(0)) < count) list = View1<long>(list.label(), count);
  return int(par_scan("viscous::list_faces", n, KOKKOS_LAMBDA(const long l, long& pos, const bool final) {
    const int i = lo0 + int(l % nx), j = lo1 + int((l / nx) % ny), k = lo2 + int(l / (long(nx) * ny));
    if (((i + j + k + par) & 1) != colour || !mask(i, j, k)) return;
    if (final) list(pos) = pack_face(i, j, k);
    ++pos;
  }));
}

void smooth_list(const Grid& g, const ViscousCoef& c, const ViscousStencil& st, const FaceField& x,
                 const FaceField& b, int f, const View1<long>& list, int count) {
  if (count > 0) dispatch<SmoothListK>(g.dim, f, g, c, st, x, b, list, count);
}

ViscousStencil allocate_stencil(const Grid& g) {
  ViscousStencil st;
  const int ns = stencil_slots(g.dim);
  for (int f = 0; f < g.dim; ++f)
    st.s[f] = View4<Real>("viscous::stencil", g.face_extent(f, 0), g.face_extent(f, 1), g.face_extent(f, 2), ns);
  return st;
}

void assemble_stencil(const Grid& g, const ViscousCoef& c, const ViscousStencil& st, int grow) {
  for (int f = 0; f < g.dim; ++f) dispatch<AssembleK>(g.dim, f, g, c, st, grow);
}

void apply(const Grid& g, const ViscousStencil& st, const FaceField& x, const FaceField& y) {
  for (int f = 0; f < g.dim; ++f) dispatch<ApplyK>(g.dim, f, g, st, x, y);
}

void residual(const Grid& g, const ViscousCoef& c, const ViscousStencil& st, const FaceField& x, const FaceField& b,
              const FaceField& r) {
  for (int f = 0; f < g.dim; ++f) dispatch<ResidualK>(g.dim, f, g, c, st, x, b, r);
}

void smooth_colour(const Grid& g, const ViscousCoef& c, const ViscousStencil& st, const FaceField& x,
                   const FaceField& b, int f, int colour) {
  dispatch<SmoothK>(g.dim, f, g, c, st, x, b, colour, c.act[f], false);
}

void smooth_colour_masked(const Grid& g, const ViscousCoef& c, const ViscousStencil& st, const FaceField& x,
                          const FaceField& b, int f, int colour, const IntField& mask) {
  dispatch<SmoothK>(g.dim, f, g, c, st, x, b, colour, mask, true);
}

}  // namespace drum::viscous
