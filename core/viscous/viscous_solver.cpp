// Hierarchy, V-cycle and GMRES of the implicit viscous solve (viscous_solver.hpp).
#include "core/viscous/viscous_solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "core/par_for.hpp"
#include "core/viscous/global_dot.hpp"

namespace drum::viscous {

namespace {

ViscousCoef allocate_coef(const Grid& g) {
  ViscousCoef c;
  c.eta_c = ScalarField("viscous::eta_c", g.extent(0), g.extent(1), g.extent(2));
  for (int f = 0; f < g.dim; ++f) {
    c.rho_f[f] = make_face_field(g, f, "viscous::rho_f");
    c.inv_diag[f] = make_face_field(g, f, "viscous::inv_diag");
  }
  for (int e = (g.dim == 3 ? 0 : 2); e < 3; ++e) {
    int n[3];
    for (int a = 0; a < 3; ++a) n[a] = g.extent(a) + ((a != e && a < g.dim) ? 1 : 0);
    c.eta_e[e] = ScalarField("viscous::eta_e", n[0], n[1], n[2]);
  }
  return c;
}

// The coarse block of g (factor 2 per axis, one ghost layer), or false when
// this block cannot be coarsened. An odd count (odd = ViscousOptions::
// odd_coarsening) coarsens to ceil(n / 2) cells on the block that ends the
// axis when the axis ends in a no-slip box wall: the wall plane hi (index
// units, halved here) then cuts the coarse grid's last cell, which
// build_walls handles; the lower end (offset) stays even, so the planes at 0
// and the block seams stay coarse grid planes. Not x and y of a drum: the
// disc bounds them, and the default splits cut them first, where an odd
// block that does not end the axis would stop the hierarchy on some rank
// counts only (z, the 3D half drum's end wall, is split last).
bool coarsen_grid(const Grid& g, const ViscousDomain& dom, int min_coarse, bool odd, Grid& c, Real3& hi) {
  c = g;
  for (int a = 0; a < g.dim; ++a) {
    const bool odd_end = odd && g.offset[a] + g.n[a] == g.n_global[a] && dom.side[a][1] == Side::no_slip &&
                         !(dom.drum && a < 2);
    if (g.offset[a] % 2 != 0 || (g.n[a] % 2 != 0 && !odd_end)) return false;
    const int n = (g.n[a] + 1) / 2, n_global = (g.n_global[a] + 1) / 2;
    if (n < 2 || n_global < min_coarse) return false;
    c.n[a] = n;
    c.offset[a] = g.offset[a] / 2;
    c.n_global[a] = n_global;
    c.ng[a] = 1;
  }
  c.h = 2 * g.h;
  for (int a = 0; a < g.dim; ++a) hi[a] /= 2;
  return true;
}

// x' = u - u_rig and b' = rhs - (rho/dt) u_rig on unknown faces, 0 elsewhere.
void deviation(const Grid& g, const ViscousCoef& c, const FaceField& u, const FaceField& rhs, const FaceField& urig,
               const FaceField& x, const FaceField& b) {
  for (int f = 0; f < g.dim; ++f) {
    const ScalarField uf = u[f], rf = rhs[f], wf = urig[f], xf = x[f], bf = b[f], rho = c.rho_f[f];
    const IntField act = c.act[f];
    const Real inv_dt = c.inv_dt;
    par_for("viscous::deviation", g.faces(f), KOKKOS_LAMBDA(const int i, const int j, const int k) {
      const bool on = act(i, j, k) != 0;
      xf(i, j, k) = on ? uf(i, j, k) - wf(i, j, k) : Real(0);
      bf(i, j, k) = on ? rf(i, j, k) - rho(i, j, k) * inv_dt * wf(i, j, k) : Real(0);
    });
  }
}

// trace >= 2, rank 0 only: where the residual left at the end of a solve
// lives (its share on stiff faces and per viscosity band, its largest faces).
void trace_residual(const Grid& g, const ViscousCoef& c, const IntField* stiff, const FaceField& r) {
  const auto eta = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.eta_c);
  double tot = 0, on_stiff = 0, band[4] = {0, 0, 0, 0};
  struct Top { double v; int f, i, j, k; bool stiff; };
  std::vector<Top> top;
  for (int f = 0; f < g.dim; ++f) {
    const auto rh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), r[f]);
    const auto sh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), stiff[f]);
    const Range3 fr = g.faces(f);
    for (int k = fr.lo[2]; k < fr.hi[2]; ++k)
      for (int j = fr.lo[1]; j < fr.hi[1]; ++j)
        for (int i = fr.lo[0]; i < fr.hi[0]; ++i) {
          const double v = double(rh(i, j, k)) * rh(i, j, k);
          tot += v;
          if (sh(i, j, k)) on_stiff += v;
          const double e = std::max(eta(i, j, k), eta(i - (f == 0), j - (f == 1), k - (f == 2)));
          band[e > 100 ? 0 : e > 1 ? 1 : e > 1e-3 ? 2 : 3] += v;
          top.push_back({v, f, i, j, k, sh(i, j, k) != 0});
        }
  }
  std::partial_sort(top.begin(), top.begin() + std::min<size_t>(8, top.size()), top.end(),
                    [](const Top& a, const Top& b) { return a.v > b.v; });
  std::fprintf(stderr, "viscous trace: residual share stiff %.3f, eta>100 %.3f, 1..100 %.3f, 1e-3..1 %.3f, air %.3f\n",
               on_stiff / tot, band[0] / tot, band[1] / tot, band[2] / tot, band[3] / tot);
  for (size_t n = 0; n < std::min<size_t>(8, top.size()); ++n) {
    const Top& t = top[n];
    std::fprintf(stderr, "viscous trace:   f %d i %d j %d k %d%s share %.3f eta %.3g | %.3g\n", t.f,
                 g.global_index(0, t.i), g.global_index(1, t.j), g.global_index(2, t.k), t.stiff ? " stiff" : "",
                 t.v / tot, double(eta(t.i, t.j, t.k)),
                 double(eta(t.i - (t.f == 0), t.j - (t.f == 1), t.k - (t.f == 2))));
  }
}

// Global count of the unknown faces of a level (each face once: the owned
// cells' lower faces; the upper outer face is a wall face).
long count_unknowns(const Decomposition& dec, const Grid& g, const ViscousCoef& c) {
  long n = 0;
  for (int f = 0; f < g.dim; ++f) {
    const IntField act = c.act[f];
    n += long(par_sum("viscous::count", g.cells(), KOKKOS_LAMBDA(const int i, const int j, const int k) {
      return Real(act(i, j, k));
    }));
  }
  return dec.sum(n);
}

// The exact coarsest solve needs the assembled rows and a global numbering
// that does not wrap (no periodic side).
bool direct_possible(const Decomposition& dec, const ViscousDomain& dom, const ViscousOptions& opt) {
  bool periodic = false;
  for (int a = 0; a < 3; ++a)
    periodic = periodic || dec.periodic()[a] != 0 || (!dom.drum && (dom.side[a][0] == Side::periodic ||
                                                                    dom.side[a][1] == Side::periodic));
  return opt.coarse_direct != 0 && opt.assembled != 0 && !periodic;
}

}  // namespace

ViscousSolver::ViscousSolver(const Decomposition& dec, const ViscousDomain& dom, ViscousOptions opt)
    : dec_(dec), dom_(dom), opt_(opt) {
  check_domain(dom, dec);
  Grid g = dec.local_grid();
  Real3 hi;  // the upper box planes in the level's index units
  for (int a = 0; a < 3; ++a) hi[a] = Real(g.n_global[a]);
  for (;;) {
    Level L;
    L.g = g;
    L.c = allocate_coef(g);
    build_walls(g, dom, L.c, hi);
    L.c.edge_mean = opt_.edge_mean;
    L.c.plane_shear = opt_.plane_shear;
    L.x = FaceField(g, "viscous::x");
    if (!lv_.empty()) L.b = FaceField(g, "viscous::b");  // level 0: precondition() points b at its input
    L.r = FaceField(g, "viscous::r");
    for (int f = 0; f < g.dim; ++f) L.stiff[f] = IntField("viscous::stiff", g.face_extent(f, 0), g.face_extent(f, 1), g.face_extent(f, 2));
    if (opt_.assembled) L.st = allocate_stencil(g);
    if (opt_.assembled && opt_.stiff_sweeps > 0 && int(lv_.size()) < opt_.stiff_levels)
      for (int f = 0; f < g.dim; ++f)
        for (int c = 0; c < 2; ++c) L.stiff_list[f][c] = View1<long>("viscous::stiff_list", 0);  // grown by list_faces
    L.unknowns = count_unknowns(dec, g, L.c);
    lv_.push_back(L);
    if (direct_possible(dec, dom, opt_) && lv_.size() > 1 && L.unknowns <= opt_.coarse_direct_max) {
      direct_ = std::make_shared<CoarseDirect>(dec, g, L.c);
      break;
    }
    Grid c;
    Real3 hi_c = hi;
    const long ok = coarsen_grid(g, dom, opt_.min_coarse, opt_.odd_coarsening != 0, c, hi_c) ? 1 : 0;
    if (dec.min(ok) == 0) break;
    g = c;
    hi = hi_c;
  }
  const Grid& g0 = lv_[0].g;
  urig_ = FaceField(g0, "viscous::u_rig");
  rigid_motion(g0, dom, urig_);
  xk_ = FaceField(g0, "viscous::xk");
  bk_ = FaceField(g0, "viscous::bk");
  rk_ = lv_[0].r;  // the V-cycle's fine residual is scratch between the Krylov residuals
  w_ = FaceField(g0, "viscous::w");
  unknowns_ = lv_[0].unknowns;
  if (opt_.trace && dec.rank() == 0) {
    for (const Level& L : lv_)
      std::fprintf(stderr, "viscous levels: %d x %d x %d, %ld unknowns\n", L.g.n_global[0], L.g.n_global[1],
                   L.g.dim == 3 ? L.g.n_global[2] : 1, L.unknowns);
    if (direct_)
      std::fprintf(stderr, "viscous levels: coarsest solved directly, n %ld, band %d / %d\n", direct_->unknowns(),
                   direct_->lower(), direct_->upper());
  }
}

void ViscousSolver::exchange(const FaceField& x, const Grid& g) const {
  for (int f = 0; f < g.dim; ++f) dec_.exchange(x[f], g, f);
}

void ViscousSolver::op_residual(int l, const FaceField& x, const FaceField& b, const FaceField& r) const {
  const Level& L = lv_[l];
  if (opt_.assembled) residual(L.g, L.c, L.st, x, b, r);
  else residual(L.g, L.c, x, b, r);
}

void ViscousSolver::op_apply(int l, const FaceField& x, const FaceField& y) const {
  const Level& L = lv_[l];
  if (opt_.assembled) apply(L.g, L.st, x, y);
  else apply(L.g, L.c, x, y);
}

void ViscousSolver::update(const FaceField& rho_f, const ScalarField& eta) {
  ScopedRegion region("viscous::update");
  Level& L0 = lv_[0];
  for (int f = 0; f < L0.g.dim; ++f) {
    Kokkos::deep_copy(L0.c.rho_f[f], rho_f[f]);
    dec_.exchange(L0.c.rho_f[f], L0.g, f);
  }
  Kokkos::deep_copy(L0.c.eta_c, eta);
  dec_.exchange(L0.c.eta_c, L0.g, -1);
  compute_edge_viscosity(L0.g, L0.c);
  for (size_t l = 1; l < lv_.size(); ++l) {
    Level& F = lv_[l - 1];
    Level& C = lv_[l];
    coarsen_coefficients(Transfer{F.g, C.g}, F.c, C.c, opt_.eta_coarsening);
    for (int f = 0; f < C.g.dim; ++f) dec_.exchange(C.c.rho_f[f], C.g, f);
    dec_.exchange(C.c.eta_c, C.g, -1);
    compute_edge_viscosity(C.g, C.c);
  }
  updated_ = true;
}

void ViscousSolver::set_dt(Real dt) {
  if (!updated_) throw std::logic_error("viscous: update() must come before solve()");
  if (!(dt > 0)) throw std::invalid_argument("viscous: dt must be > 0");
  ScopedRegion region("viscous::set_dt");
  for (auto& L : lv_) {
    L.c.inv_dt = 1 / dt;
    const int grow = corners_on() && &L == &lv_[0] ? 1 : 0;
    if (opt_.assembled) assemble_stencil(L.g, L.c, L.st, grow);
    else compute_inv_diag(L.g, L.c);
    if (opt_.stiff_sweeps > 0 && int(&L - &lv_[0]) < opt_.stiff_levels)
      for (int f = 0; f < L.g.dim; ++f) {
        dec_.exchange(L.c.inv_diag[f], L.g, f);  // the neighbours across a block edge: same set on any rank count
        mark_stiff(L.g, L.c, f, opt_.stiff_ratio, L.stiff[f], grow);
        if (opt_.wall_layers > 0)
          mark_wall_band(L.g, L.c, f, opt_.wall_layers, opt_.wall_band, Real(10), L.stiff[f], grow);
        if (opt_.assembled)
          for (int c = 0; c < 2; ++c) L.stiff_count[f][c] = list_faces(L.g, f, c, L.stiff[f], L.stiff_list[f][c]);
      }
    if (direct_ && &L == &lv_.back()) direct_->factor(L.st);
    if (grow)
      for (int e = (L.g.dim == 3 ? 0 : 2); e < 3; ++e) {
        const int n_all = list_edges(L.g, L.stiff, e, -1, edge_all_);  // one scan of the box, then per colour
        for (int c = 0; c < edge_colours(L.g.dim); ++c) {
          L.edge_count[e][c] = pick_edges(L.g, e, c, edge_all_, n_all, L.edge_list[e][c]);
          factor_edges(L.g, L.st, e, L.edge_list[e][c], L.edge_count[e][c], L.edge_lu[e][c], L.edge_piv[e][c]);
        }
      }
  }
}

void ViscousSolver::sweep(int l, bool forward, bool stiff_only) {
  Level& L = lv_[l];
  const int dim = L.g.dim;
  for (int n = 0; n < dim; ++n) {
    const int f = forward ? n : dim - 1 - n;
    for (int s = 0; s < 2; ++s) {
      const int col = forward ? s : 1 - s;
      if (opt_.assembled) {
        if (stiff_only) smooth_list(L.g, L.c, L.st, L.x, L.b, f, L.stiff_list[f][col], L.stiff_count[f][col]);
        else smooth_colour(L.g, L.c, L.st, L.x, L.b, f, col);
      } else if (stiff_only) {
        smooth_colour_masked(L.g, L.c, L.x, L.b, f, col, L.stiff[f]);
      } else {
        smooth_colour(L.g, L.c, L.x, L.b, f, col);
      }
      dec_.exchange(L.x[f], L.g, f);
    }
  }
}

// Edge blocks: assembled rows, stiff faces marked, 2 ghost layers on the fine
// level, no periodic side (the mod-3 colours must not wrap).
bool ViscousSolver::corners_on() const {
  const Grid& g = lv_[0].g;
  bool periodic = false;
  for (int a = 0; a < g.dim; ++a) periodic = periodic || (!dom_.drum && dom_.side[a][0] == Side::periodic);
  bool ghosts = true;
  for (int a = 0; a < g.dim; ++a) ghosts = ghosts && g.ng[a] >= 2;
  return opt_.corner_sweeps > 0 && opt_.assembled && opt_.stiff_sweeps > 0 && opt_.stiff_levels > 0 && ghosts &&
         !periodic;
}

void ViscousSolver::corner_pass(int l, bool forward) {
  Level& L = lv_[l];
  if (l != 0 || !corners_on()) return;
  ScopedRegion region("viscous::corners");
  const int e0 = L.g.dim == 3 ? 0 : 2, ne = 3 - e0, nc = edge_colours(L.g.dim);
  for (int n = 0; n < ne * nc; ++n) {
    const int m = forward ? n : ne * nc - 1 - n;
    const int e = e0 + m / nc, c = m % nc, a = e == 0 ? 1 : 0, b = e == 2 ? 1 : 2;
    smooth_edges(L.g, L.c, L.st, L.x, L.b, e, L.edge_list[e][c], L.edge_count[e][c], L.edge_lu[e][c],
                 L.edge_piv[e][c]);
    dec_.exchange(L.x[a], L.g, a);  // the block writes families a and b only
    dec_.exchange(L.x[b], L.g, b);
  }
}

// The local relaxation around the coarse correction of level l: the stiff
// sweeps, then the edge blocks before it (pre); the reverse after it. Both
// (`both`, the one-level hierarchy): stiff sweeps, blocks, stiff sweeps.
void ViscousSolver::local_relaxation(int l, bool pre, bool both) {
  const int n_stiff = l < opt_.stiff_levels ? opt_.stiff_sweeps : 0;
  auto stiff = [&] {
    ScopedRegion region("viscous::stiff");
    for (int s = 0; s < n_stiff; ++s) { sweep(l, true, true); sweep(l, false, true); }
  };
  if (pre || both) stiff();
  for (int s = 0; s < opt_.corner_sweeps; ++s) { corner_pass(l, true); corner_pass(l, false); }
  if (!pre || both) stiff();
}

void ViscousSolver::vcycle(int l) {
  Level& L = lv_[l];
  if (l + 1 == levels()) {
    ScopedRegion region("viscous::coarsest");
    if (l > 0 && direct_) {
      direct_->solve(L.b, L.x);
      return;
    }
    if (l > 0) {
      for (int s = 0; s < opt_.coarse_sweeps; ++s) { sweep(l, true); sweep(l, false); }
      return;
    }
    // One level (no block coarsens, e.g. an odd cell count along z: the 3D
    // santos half drum): the coarse sweeps split round the local relaxation
    // of the finest level, a V-cycle with no coarse correction; one block
    // pass between the stiff sweeps (two back to back gave the same maximum
    // on santos 3D 24, docs/viscous.md).
    const int half = opt_.coarse_sweeps / 2;
    for (int s = 0; s < half; ++s) { sweep(l, true); sweep(l, false); }
    local_relaxation(l, true, true);
    for (int s = half; s < opt_.coarse_sweeps; ++s) { sweep(l, true); sweep(l, false); }
    return;
  }
  const int n_pre = l > 0 && opt_.coarse_pre_sweeps >= 0 ? opt_.coarse_pre_sweeps : opt_.pre_sweeps;
  const int n_post = l > 0 && opt_.coarse_post_sweeps >= 0 ? opt_.coarse_post_sweeps : opt_.post_sweeps;
  for (int s = 0; s < n_pre; ++s) sweep(l, true);
  local_relaxation(l, true);
  op_residual(l, L.x, L.b, L.r);
  exchange(L.r, L.g);
  Level& C = lv_[l + 1];
  const Transfer t{L.g, C.g, opt_.side_transfer};
  restrict_residual(t, L.c, L.r, C.c, C.b);
  set_zero(C.g, C.x);
  const int n_visits = l + 2 == levels() || l >= opt_.gamma_levels ? 1 : opt_.gamma;
  for (int q = 0; q < n_visits; ++q) vcycle(l + 1);
  prolong_add(t, C.x, L.c, L.x);
  exchange(L.x, L.g);
  local_relaxation(l, false);
  for (int s = 0; s < n_post; ++s) sweep(l, false);
}

// M^-1 v: one V-cycle from zero with v as the fine right-hand side (read
// only, so level 0 keeps no copy of it); the result is lv_[0].x, ghosts
// exchanged, valid until the next call.
const FaceField& ViscousSolver::precondition(const FaceField& v) {
  ScopedRegion region("viscous::vcycle");
  Level& L = lv_[0];
  L.b = v;
  if (corners_on()) exchange(L.b, L.g);  // the corner blocks read the first ghost layer of b (only the ghosts change)
  set_zero(L.g, L.x);
  vcycle(0);
  return L.x;
}

Real ViscousSolver::norm(const FaceField& x) const { return std::sqrt(global_dot(dec_, lv_[0].g, x, x)); }

void ViscousSolver::to_deviation(const FaceField& u, const FaceField& rhs) {
  const Grid& g = lv_[0].g;
  deviation(g, lv_[0].c, u, rhs, urig_, xk_, bk_);
  exchange(xk_, g);
}

// One (F)GMRES cycle from xk_ (residual rk_ on entry), at most max_it
// iterations; returns the residual norm recomputed from A, counts iterations in it.
Real ViscousSolver::gmres_cycle(Real tol_abs, int max_it, int& it) {
  const Grid& g = lv_[0].g;
  const int m = max_it;
  // The bases grow with the iterations a solve actually takes (memory: the
  // most iterations of one cycle so far, not the restart length).
  if (V_.empty()) V_.emplace_back(g, "viscous::V");
  std::vector<Real> H((m + 1) * m, 0), cs(m, 0), sn(m, 0), s(m + 1, 0);
  const Real beta = norm(rk_);
  if (beta <= tol_abs) return beta;
  for (int f = 0; f < g.dim; ++f) Kokkos::deep_copy(V_[0][f], Real(0));
  axpby(g, 1 / beta, rk_, 0, V_[0]);
  s[0] = beta;
  int j = 0;
  Real res = beta;
  for (; j < m && res > tol_abs; ++j) {
    if (int(V_.size()) <= j + 1) V_.emplace_back(g, "viscous::V");
    const FaceField& z = precondition(V_[j]);
    if (opt_.flexible) {
      if (int(Z_.size()) <= j) Z_.emplace_back(g, "viscous::Z");
      axpby(g, 1, z, 0, Z_[j]);
    }
    ScopedRegion region("viscous::krylov");
    op_apply(0, z, w_);
    for (int i = 0; i <= j; ++i) {
      const Real hij = global_dot(dec_, g, w_, V_[i]);
      H[i + j * (m + 1)] = hij;
      axpby(g, -hij, V_[i], 1, w_);
    }
    const Real hn = norm(w_);
    H[j + 1 + j * (m + 1)] = hn;
    if (hn > 0) axpby(g, 1 / hn, w_, 0, V_[j + 1]);
    for (int i = 0; i < j; ++i) {  // apply the earlier rotations to column j
      const Real a = H[i + j * (m + 1)], b = H[i + 1 + j * (m + 1)];
      H[i + j * (m + 1)] = cs[i] * a + sn[i] * b;
      H[i + 1 + j * (m + 1)] = -sn[i] * a + cs[i] * b;
    }
    const Real a = H[j + j * (m + 1)], b = H[j + 1 + j * (m + 1)];
    const Real rr = std::hypot(a, b);
    cs[j] = rr > 0 ? a / rr : 1;
    sn[j] = rr > 0 ? b / rr : 0;
    H[j + j * (m + 1)] = rr;
    H[j + 1 + j * (m + 1)] = 0;
    s[j + 1] = -sn[j] * s[j];
    s[j] = cs[j] * s[j];
    res = std::fabs(s[j + 1]);
    ++it;
    if (opt_.trace && dec_.rank() == 0) std::fprintf(stderr, "viscous trace: it %d res %.3e\n", it, res / trace_scale_);
  }
  std::vector<Real> y(j, 0);  // back substitution H y = s
  for (int i = j - 1; i >= 0; --i) {
    Real v = s[i];
    for (int q = i + 1; q < j; ++q) v -= H[i + q * (m + 1)] * y[q];
    y[i] = H[i + i * (m + 1)] != 0 ? v / H[i + i * (m + 1)] : 0;
  }
  update_solution(y, j);
  op_residual(0, xk_, bk_, rk_);
  return norm(rk_);
}

// xk_ += sum_i y_i Z_i (flexible) or M^-1 (sum_i y_i V_i): the same to
// round-off for the fixed V-cycle, at one V-cycle instead of the Z basis.
void ViscousSolver::update_solution(const std::vector<Real>& y, int j) {
  const Grid& g = lv_[0].g;
  if (j == 0) return;
  if (opt_.flexible) {
    for (int i = 0; i < j; ++i) axpby(g, y[i], Z_[i], 1, xk_);
  } else {
    for (int i = 0; i < j; ++i) axpby(g, y[i], V_[i], i == 0 ? 0 : 1, w_);
    axpby(g, 1, precondition(w_), 1, xk_);
  }
  exchange(xk_, g);
}

// xk_ = c xk_ with c = (A x, b') / (A x, A x), the least-squares multiple of
// the caller's deviation: its residual is at most that of the guess (c = 1)
// and of the rigid rotation (c = 0), and c is continuous in the inputs (no
// switch that could fall differently on 1 and 2 ranks). In a stiff plug
// (dt eta / (rho h^2) ~ 1e3) a guess that is not yet rigid carries a viscous
// force eta lap(x) of ~50 ||rhs|| (santos 3D step 2), c then goes to ~0.
void ViscousSolver::scale_guess() {
  const Grid& g = lv_[0].g;
  op_apply(0, xk_, w_);
  const Real ww = global_dot(dec_, g, w_, w_), wb = global_dot(dec_, g, w_, bk_);
  const Real c = ww > 0 ? wb / ww : Real(0);
  axpby(g, 0, w_, c, xk_);  // every face with its ghosts: xk_ stays exchanged
  last_guess_scale_ = c;
}

// xk_ = the deviation of the caller's guess, or that plus the last
// increment when it has the smaller residual; rk_ its residual, returns its
// norm. incr_ keeps the caller's guess (solve() turns it into the increment).
Real ViscousSolver::initial_guess(Real dt) {
  const Grid& g = lv_[0].g;
  if (opt_.scaled_guess) scale_guess();
  op_residual(0, xk_, bk_, rk_);
  Real res = norm(rk_);
  if (!opt_.guess) return res;
  if (incr_[0].size() == 0) {
    incr_ = FaceField(g, "viscous::incr");
    axpby(g, 1, xk_, 0, incr_);
    return res;
  }
  const bool candidate = dt_prev_ > 0;
  if (candidate) {
    axpby(g, 1, xk_, 0, w_);
    axpby(g, dt / dt_prev_, incr_, 1, w_);
  }
  axpby(g, 1, xk_, 0, incr_);
  if (candidate) {
    op_residual(0, w_, bk_, rk_);
    const Real res1 = norm(rk_);
    if (res1 < res) {
      std::swap(xk_, w_);
      res = res1;
    } else {
      op_residual(0, xk_, bk_, rk_);
    }
  }
  return res;
}

SolveStats ViscousSolver::solve(FaceField& u, const FaceField& rhs, Real dt, Real tol, int max_cycles) {
  ScopedRegion region("viscous::solve");
  set_dt(dt);
  const Grid& g = lv_[0].g;
  to_deviation(u, rhs);
  Real scale = 0;
  {
    FaceField& tmp = w_;
    for (int f = 0; f < g.dim; ++f) {
      const ScalarField rf = rhs[f], tf = tmp[f];
      const IntField act = lv_[0].c.act[f];
      par_for("viscous::rhs_mask", g.all_faces(f), KOKKOS_LAMBDA(const int i, const int j, const int k) {
        tf(i, j, k) = act(i, j, k) ? rf(i, j, k) : Real(0);
      });
    }
    scale = norm(tmp);
  }
  if (!(scale > 0)) scale = 1;
  SolveStats st;
  Real res = initial_guess(dt);
  st.initial_residual = res / scale;
  trace_scale_ = scale;
  if (opt_.trace && dec_.rank() == 0)
    std::fprintf(stderr, "viscous trace: dt %.4e initial %.3e (|rhs| %.3e, guess scale %.3e)\n", dt,
                 st.initial_residual, scale, last_guess_scale_);
  while (res / scale > tol && st.iterations < max_cycles) {
    const int m = std::min(opt_.restart, max_cycles - st.iterations);
    res = gmres_cycle(tol * scale, m, st.iterations);
  }
  st.final_residual = res / scale;
  st.converged = st.final_residual <= tol;
  if (opt_.trace >= 2 && dec_.rank() == 0) trace_residual(g, lv_[0].c, lv_[0].stiff, rk_);
  if (opt_.guess) {
    axpby(g, 1, xk_, -1, incr_);  // incr_ held the guess on entry
    dt_prev_ = dt;
  }
  for (int f = 0; f < g.dim; ++f) {
    const ScalarField uf = u[f], xf = xk_[f], wf = urig_[f];
    par_for("viscous::from_deviation", g.faces(f), KOKKOS_LAMBDA(const int i, const int j, const int k) {
      uf(i, j, k) = xf(i, j, k) + wf(i, j, k);
    });
    dec_.exchange(u[f], g, f);
  }
  return st;
}

void ViscousSolver::viscous_force(const FaceField& u, FaceField& force) {
  const Grid& g = lv_[0].g;
  const Real saved = lv_[0].c.inv_dt;
  lv_[0].c.inv_dt = 0;
  to_deviation(u, u);
  apply(g, lv_[0].c, xk_, force);
  lv_[0].c.inv_dt = saved;
  for (int f = 0; f < g.dim; ++f) {
    const ScalarField ff = force[f];
    const IntField act = lv_[0].c.act[f];
    par_for("viscous::force_sign", g.faces(f), KOKKOS_LAMBDA(const int i, const int j, const int k) {
      ff(i, j, k) = act(i, j, k) ? -ff(i, j, k) : Real(0);
    });
  }
}

Real ViscousSolver::relative_residual(const FaceField& u, const FaceField& rhs, Real dt) {
  set_dt(dt);
  const Grid& g = lv_[0].g;
  to_deviation(u, rhs);
  residual(g, lv_[0].c, xk_, bk_, rk_);
  for (int f = 0; f < g.dim; ++f) {
    const ScalarField rf = rhs[f], tf = w_[f];
    const IntField act = lv_[0].c.act[f];
    par_for("viscous::rhs_mask", g.all_faces(f), KOKKOS_LAMBDA(const int i, const int j, const int k) {
      tf(i, j, k) = act(i, j, k) ? rf(i, j, k) : Real(0);
    });
  }
  const Real scale = norm(w_);
  return norm(rk_) / (scale > 0 ? scale : 1);
}

}  // namespace drum::viscous
