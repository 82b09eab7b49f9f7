// Grid transfers of the viscous multigrid (viscous_ops.hpp): face-centred
// full weighting and its transpose, and the coarse coefficients. Indices go
// through global indices, so a block's ghost faces map like its interior.
#include "core/par_for.hpp"
#include "kernels/viscous/viscous_ops.hpp"

namespace drum::viscous {

namespace {

KOKKOS_INLINE_FUNCTION int floor_half(int x) { return x >= 0 ? x / 2 : -((1 - x) / 2); }

// Taps of the prolongation of fine storage index i along axis a for a face
// of family f: up to two coarse storage indices and their weights.
struct Taps {
  int idx[2];
  Real w[2];
  int n;
};

// A tap on a coarse cell (face, a == f) beyond a box side along a holds no
// value: with `sides` it becomes its inside neighbour times g, the linear
// extrapolation of the side's condition (Wesseling 1992, §5.3): +1 across a
// mirror, -(beyond) / (inside) to zero on a no-slip plane, distances from
// the plane (hi = the fine plane / 2 in coarse index units; on a grid plane
// -1 for centres and 0 for faces). Exact for linear fields that obey the
// side, as the fine and coarse operators are; without it the beyond cells
// read 0, a wall halfway between the coarse centres (u at the symmetry
// plane prolonged at 3/4). Not x, y of a drum (the disc is the wall there).
KOKKOS_INLINE_FUNCTION void side_taps(const WallSpec& w, const Grid& cg, int a, int f, Taps& t) {
  if (!has_box_sides(w, a)) return;
  const Real hi = w.hi[a] / 2;
  for (int n = 0; n < t.n; ++n) {
    const int J = cg.global_index(a, t.idx[n]);
    const Real x = index_centre(a, f, J);
    if (a != f && J < 0) {  // the lower side's ghost, centre -1/2
      t.w[n] *= w.side[a][0] == 2 ? Real(1) : Real(-1);
      t.idx[n] += 1;
    } else if (x >= hi && x - 1 < hi) {  // beyond the upper side, its inside neighbour below
      const Real g = w.side[a][1] == 2 ? Real(1) : -(x - hi) / (hi - (x - 1));
      t.w[n] *= g;
      t.idx[n] -= 1;
    }
  }
}

KOKKOS_INLINE_FUNCTION Taps prolong_taps(const Grid& fg, const Grid& cg, int a, int f, int i) {
  Taps t;
  const int gi = fg.offset[a] + i - fg.ng[a];
  const int gI = floor_half(gi);
  const int I = gI - cg.offset[a] + cg.ng[a];
  const bool even = (gi - 2 * gI) == 0;
  if (a == f) {
    if (even) { t.n = 1; t.idx[0] = I; t.w[0] = 1; }
    else { t.n = 2; t.idx[0] = I; t.idx[1] = I + 1; t.w[0] = t.w[1] = Real(0.5); }
  } else {
    t.n = 2; t.idx[0] = I; t.w[0] = Real(0.75);
    t.idx[1] = even ? I - 1 : I + 1; t.w[1] = Real(0.25);
  }
  return t;
}

// The taps along every axis (2D: k alone), the sides' extrapolation with `sides`.
KOKKOS_INLINE_FUNCTION void face_taps(const Grid& fg, const Grid& cg, const WallSpec& w, bool sides, int f, int i,
                                      int j, int k, Taps* t) {
  const int idx[3] = {i, j, k};
  for (int a = 0; a < 3; ++a) {
    if (a < fg.dim) {
      t[a] = prolong_taps(fg, cg, a, f, idx[a]);
      if (sides) side_taps(w, cg, a, f, t[a]);
    } else {
      t[a].n = 1; t[a].idx[0] = k; t[a].w[0] = 1;
    }
  }
}

// The weight with which coarse storage index C enters the taps t.
KOKKOS_INLINE_FUNCTION Real tap_weight(const Taps& t, int C) {
  Real s = 0;
  for (int n = 0; n < t.n; ++n) s += t.idx[n] == C ? t.w[n] : Real(0);
  return s;
}

}  // namespace

void prolong_add(const Transfer& t, const FaceField& x_coarse, const ViscousCoef& fine, const FaceField& x_fine) {
  const Grid fg = t.fine, cg = t.coarse;
  const WallSpec w = fine.walls;
  const bool sides = t.side_taps != 0;
  for (int f = 0; f < fg.dim; ++f) {
    const ScalarField xc = x_coarse[f], xf = x_fine[f];
    const IntField act = fine.act[f];
    par_for("viscous::prolong_add", fg.faces(f), KOKKOS_LAMBDA(const int i, const int j, const int k) {
      if (!act(i, j, k)) return;
      Taps tp[3];
      face_taps(fg, cg, w, sides, f, i, j, k, tp);
      Real s = 0;
      for (int c = 0; c < tp[2].n; ++c)
        for (int b = 0; b < tp[1].n; ++b)
          for (int a = 0; a < tp[0].n; ++a)
            s += tp[0].w[a] * tp[1].w[b] * tp[2].w[c] * xc(tp[0].idx[a], tp[1].idx[b], tp[2].idx[c]);
      xf(i, j, k) += s;
    });
  }
}

namespace {

// restrict_residual for one (dim, family): the window's bounds are then
// compile-time constants and its loops unroll. The taps along axis a depend
// on the fine index along a alone, so the weights of the window's 4 (3 along
// f) offsets per axis are formed once per coarse face instead of face_taps
// for each of its 12 (2D) / 48 (3D) fine faces (issue 8: restrict_residual
// was 9 % of a santos 2D N = 80 step). The products and the sum are
// face_taps' / tap_weight's, in their order: the same bits.
template <int D, int F>
void restrict_family(const Grid& fg, const Grid& cg, const WallSpec& w, bool sides, const ScalarField& rf,
                     const ScalarField& bc, const IntField& act, const IntField& act_f) {
  constexpr Real norm = D == 3 ? Real(0.125) : Real(0.25);
  const int ni = act_f.extent_int(0), nj = act_f.extent_int(1), nk = act_f.extent_int(2);
  par_for("viscous::restrict_residual", cg.faces(F), KOKKOS_LAMBDA(const int I, const int J, const int K) {
    if (!act(I, J, K)) { bc(I, J, K) = 0; return; }
    const int C[3] = {I, J, K};
    // window offsets along each axis: -1 .. 2 across, -1 .. 1 along F, 0 along z in 2D
    const int lo[3] = {-1, -1, D == 3 ? -1 : 0};
    const int hi[3] = {F == 0 ? 1 : 2, F == 1 ? 1 : 2, D == 3 ? (F == 2 ? 1 : 2) : 0};
    int base[3];
    for (int a = 0; a < 3; ++a) base[a] = a < D ? 2 * (C[a] - cg.ng[a]) + fg.ng[a] : C[a];
    Real wt[3][4];
    for (int a = 0; a < 3; ++a)
      for (int o = lo[a]; o <= hi[a]; ++o) {
        Taps t;
        if (a < D) {
          t = prolong_taps(fg, cg, a, F, base[a] + o);
          if (sides) side_taps(w, cg, a, F, t);
        } else {
          t.n = 1; t.idx[0] = base[a] + o; t.w[0] = 1;
        }
        wt[a][o - lo[a]] = tap_weight(t, C[a]);
      }
    Real s = 0;
    for (int c = lo[2]; c <= hi[2]; ++c)
      for (int bb = lo[1]; bb <= hi[1]; ++bb)
        for (int a = lo[0]; a <= hi[0]; ++a) {
          const int i = base[0] + a, j = base[1] + bb, k = base[2] + c;
          // ceil(n / 2) coarse cells: the last one's window may end past the fine storage
          if (i >= ni || j >= nj || k >= nk || !act_f(i, j, k)) continue;
          s += wt[0][a - lo[0]] * wt[1][bb - lo[1]] * wt[2][c - lo[2]] * rf(i, j, k);
        }
    bc(I, J, K) = norm * s;
  });
}

}  // namespace

// The transpose of prolong_add / 2^dim: every active fine face in the window
// of the coarse face (offsets -1 .. 2 across, -1 .. 1 along f) adds its
// residual times the weight with which it reads this coarse face.
void restrict_residual(const Transfer& t, const ViscousCoef& fine, const FaceField& r, const ViscousCoef& coarse,
                       const FaceField& b) {
  const Grid& fg = t.fine;
  const Grid& cg = t.coarse;
  const bool sides = t.side_taps != 0;
  for (int f = 0; f < fg.dim; ++f) {
    if (fg.dim == 2 && f == 0) restrict_family<2, 0>(fg, cg, fine.walls, sides, r[f], b[f], coarse.act[f], fine.act[f]);
    else if (fg.dim == 2) restrict_family<2, 1>(fg, cg, fine.walls, sides, r[f], b[f], coarse.act[f], fine.act[f]);
    else if (f == 0) restrict_family<3, 0>(fg, cg, fine.walls, sides, r[f], b[f], coarse.act[f], fine.act[f]);
    else if (f == 1) restrict_family<3, 1>(fg, cg, fine.walls, sides, r[f], b[f], coarse.act[f], fine.act[f]);
    else restrict_family<3, 2>(fg, cg, fine.walls, sides, r[f], b[f], coarse.act[f], fine.act[f]);
  }
}

void coarsen_coefficients(const Transfer& t, const ViscousCoef& fine, const ViscousCoef& coarse, int eta_mean) {
  const Grid fg = t.fine, cg = t.coarse;
  const int dim = fg.dim;
  for (int f = 0; f < dim; ++f) {
    const ScalarField rf = fine.rho_f[f], rc = coarse.rho_f[f];
    const IntField act_f = fine.act[f];
    par_for("viscous::coarsen_rho", cg.faces(f), KOKKOS_LAMBDA(const int I, const int J, const int K) {
      const int C[3] = {I, J, K};
      int base[3], nt[3];
      for (int a = 0; a < 3; ++a) {
        base[a] = a < dim ? 2 * (C[a] - cg.ng[a]) + fg.ng[a] : C[a];
        nt[a] = (a < dim && a != f) ? 2 : 1;
      }
      Real s_act = 0, s_all = 0;
      int n_act = 0, n_all = 0;
      for (int c = 0; c < nt[2]; ++c)
        for (int b = 0; b < nt[1]; ++b)
          for (int a = 0; a < nt[0]; ++a) {
            const Real v = rf(base[0] + a, base[1] + b, base[2] + c);
            s_all += v; ++n_all;
            if (act_f(base[0] + a, base[1] + b, base[2] + c)) { s_act += v; ++n_act; }
          }
      rc(I, J, K) = n_act > 0 ? s_act / n_act : s_all / n_all;
    });
  }
  const ScalarField ef = fine.eta_c, ec = coarse.eta_c;
  const IntField open_f = fine.open_c;
  par_for("viscous::coarsen_eta", cg.cells(), KOKKOS_LAMBDA(const int I, const int J, const int K) {
    const int C[3] = {I, J, K};
    int base[3], nt[3];
    for (int a = 0; a < 3; ++a) {
      base[a] = a < dim ? 2 * (C[a] - cg.ng[a]) + fg.ng[a] : C[a];
      nt[a] = a < dim ? 2 : 1;
    }
    Real s_open = 0, s_all = 0, s_inv = 0, v_max = 0;
    int n_open = 0, n_all = 0;
    for (int c = 0; c < nt[2]; ++c)
      for (int b = 0; b < nt[1]; ++b)
        for (int a = 0; a < nt[0]; ++a) {
          const Real v = ef(base[0] + a, base[1] + b, base[2] + c);
          s_all += v; ++n_all;
          if (open_f(base[0] + a, base[1] + b, base[2] + c)) {
            s_open += v; ++n_open;
            s_inv += v > 0 ? Real(1) / v : Real(1e300);
            v_max = kmath::max(v_max, v);
          }
        }
    if (n_open == 0) ec(I, J, K) = s_all / n_all;
    else if (eta_mean == 1) ec(I, J, K) = Real(n_open) / s_inv;
    else if (eta_mean == 2) ec(I, J, K) = v_max;
    else ec(I, J, K) = s_open / n_open;
  });
}

}  // namespace drum::viscous
