// Launches on the assembled viscous rows (viscous_stencil.hpp): assembly,
// apply, residual and the red-black Gauss-Seidel colour sweep. The kernels
// are instantiated per (dim, family) so that every slot offset is a
// compile-time constant: a row is then 2 NS loads and NS fused multiply-adds.

#include "core/par_for.hpp"
#include "kernels/viscous/viscous_ops.hpp"

namespace drum::viscous {

namespace {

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
    const FaceAccess xa = face_access(x);
    const View4<Real> s = st.s[F];
    const ScalarField yf = y[F];
    par_for("viscous::apply_stencil", g.faces(F), KOKKOS_LAMBDA(const int i, const int j, const int k) {
      yf(i, j, k) = stencil_row<D, F>(s, xa, i, j, k);
    });
  }
};

template <int D, int F>
struct ResidualK {
  static void run(const Grid& g, const ViscousCoef& c, const ViscousStencil& st, const FaceField& x,
                  const FaceField& b, const FaceField& r) {
    const FaceAccess xa = face_access(x);
    const View4<Real> s = st.s[F];
    const ScalarField bf = b[F], rf = r[F];
    const IntField act = c.act[F];
    par_for("viscous::residual_stencil", g.faces(F), KOKKOS_LAMBDA(const int i, const int j, const int k) {
      rf(i, j, k) = act(i, j, k) ? bf(i, j, k) - stencil_row<D, F>(s, xa, i, j, k) : Real(0);
    });
  }
};

// One colour over half the x extent: i runs over the faces of that colour
// only (no skipped iterations); inactive faces have inv_diag = 0.
template <int D, int F>
struct SmoothK {
  static void run(const Grid& g, const ViscousCoef& c, const ViscousStencil& st, const FaceField& x,
                  const FaceField& b, int colour, const IntField& mask, bool masked) {
    const FaceAccess xa = face_access(x);
    const View4<Real> s = st.s[F];
    const ScalarField xf = x[F], bf = b[F], d = c.inv_diag[F];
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
      xf(i, j, k) += (bf(i, j, k) - stencil_row<D, F>(s, xa, i, j, k)) * d(i, j, k);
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
  static void run(const Grid& g, const ViscousCoef& c, const ViscousStencil& st, const FaceField& x,
                  const FaceField& b, const View1<int>& list, int count) {
    const FaceAccess xa = face_access(x);
    const View4<Real> s = st.s[F];
    const ScalarField xf = x[F], bf = b[F], d = c.inv_diag[F];
    const Range3 fr = g.faces(F);
    const int lo0 = fr.lo[0], lo1 = fr.lo[1], lo2 = fr.lo[2], nx = fr.extent(0), ny = fr.extent(1);
    Range3 r;
    r.lo[0] = r.lo[1] = r.lo[2] = 0;
    r.hi[0] = count;
    r.hi[1] = r.hi[2] = 1;
    par_for("viscous::smooth_list", r, KOKKOS_LAMBDA(const int n, const int, const int) {
      const int l = list(n);
      const int i = lo0 + l % nx, j = lo1 + (l / nx) % ny, k = lo2 + l / (nx * ny);
      xf(i, j, k) += (bf(i, j, k) - stencil_row<D, F>(s, xa, i, j, k)) * d(i, j, k);
    });
  }
};

}  // namespace

int list_faces(const Grid& g, int f, int colour, const IntField& mask, View1<int>& list) {
  const Range3 fr = g.faces(f);
  const int lo0 = fr.lo[0], lo1 = fr.lo[1], lo2 = fr.lo[2], nx = fr.extent(0), ny = fr.extent(1);
  const int par = g.offset[0] - g.ng[0] + g.offset[1] - g.ng[1] + g.offset[2] - g.ng[2];
  const long n = fr.size();
  // Count first: the list grows to the most faces seen so far (stiff faces
  // are a thin layer; a list as long as the faces was 24 B per 3D cell).
  const long count = par_scan("viscous::count_faces", n, KOKKOS_LAMBDA(const long l, long& pos, const bool) {
    const int i = lo0 + int(l % nx), j = lo1 + int((l / nx) % ny), k = lo2 + int(l / (long(nx) * ny));
    if (((i + j + k + par) & 1) == colour && mask(i, j, k)) ++pos;
  });
  if (long(list.extent(0)) < count) list = View1<int>(list.label(), count);
  return int(par_scan("viscous::list_faces", n, KOKKOS_LAMBDA(const long l, long& pos, const bool final) {
    const int i = lo0 + int(l % nx), j = lo1 + int((l / nx) % ny), k = lo2 + int(l / (long(nx) * ny));
    if (((i + j + k + par) & 1) != colour || !mask(i, j, k)) return;
    if (final) list(pos) = int(l);
    ++pos;
  }));
}

void smooth_list(const Grid& g, const ViscousCoef& c, const ViscousStencil& st, const FaceField& x,
                 const FaceField& b, int f, const View1<int>& list, int count) {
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
