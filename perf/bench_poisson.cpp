// Kernel lines of the pressure multigrid: red-black smoother, residual and
// the transfers on a 2D and a 3D box of unit couplings (cut cells change the
// values, not the memory traffic). Compulsory bytes, 8 per double:
//   smoother (both colours)  read c per family + b, read+write x
//   residual                 read c per family + x + b, write r
//   restriction              read the fine r, write the coarse b
//   prolongation             read fine x + fine mask + coarse x + coarse mask, write fine x
#include "core/fields.hpp"
#include "kernels/multigrid/multigrid_ops.hpp"
#include "kernels/poisson/poisson_ops.hpp"
#include "perf/kernel_bench.hpp"

namespace {

using namespace drum;

std::vector<perf::KernelResult> bench_poisson(const perf::BenchContext& ctx) {
  std::vector<perf::KernelResult> out;
  for (int dim : {2, 3}) {
    const int n = ctx.cells > 0 ? ctx.cells : (dim == 2 ? 1024 : 128);
    const Grid g = make_global_grid(dim, {{n, n, dim == 3 ? n : 1}}, 1.0 / n, {{0, 0, 0}}, 1);
    Grid gc = g;
    for (int a = 0; a < dim; ++a) gc.n[a] = gc.n_global[a] = n / 2;
    const mg::Transfer t{g, gc, {{2, 2, dim == 3 ? 2 : 1}}};
    poisson::PoissonCoef A;
    A.dim = dim;
    for (int f = 0; f < dim; ++f) {
      A.c[f] = make_face_field(g, f, "bench::c");
      Kokkos::deep_copy(A.c[f], 1.0);
    }
    ScalarField x = make_cell_field(g, "bench::x"), b = make_cell_field(g, "bench::b"), r = make_cell_field(g, "bench::r"),
                mask = make_cell_field(g, "bench::mask"), xc = make_cell_field(gc, "bench::xc"),
                mc = make_cell_field(gc, "bench::mc");
    Kokkos::deep_copy(b, 1.0);
    Kokkos::deep_copy(mask, 1.0);
    Kokkos::deep_copy(mc, 1.0);
    const long cells = g.interior_cells(), coarse = gc.interior_cells();
    const double w = 8.0;
    const std::string sfx = dim == 2 ? "_2d" : "_3d";
    const double s_smooth = perf::time_median([&] {
      mg::smooth_red_black(g, A, x, b, 0);
      mg::smooth_red_black(g, A, x, b, 1);
    });
    out.push_back({"mg::smooth_red_black" + sfx, cells, s_smooth, w * cells * (dim + 3)});
    const double s_res = perf::time_median([&] { poisson::compute_residual(g, A, x, b, r); });
    out.push_back({"poisson::residual" + sfx, cells, s_res, w * cells * (dim + 3)});
    const double s_apply = perf::time_median([&] { mg::apply_dot(g, A, x, r); });
    out.push_back({"mg::apply_dot" + sfx, cells, s_apply, w * cells * (dim + 2)});
    // The fused residual + restriction of the cycle (mean restriction: the
    // fine residual is not stored; operator-dependent: r / den in one pass).
    const double s_rr = perf::time_median([&] { mg::restrict_residual(t, A, x, b, xc); });
    out.push_back({"mg::restrict_residual" + sfx, cells, s_rr, w * (cells * (dim + 2) + coarse)});
    const double s_rd = perf::time_median([&] { mg::residual_over_den(g, A, x, b, mask, r); });
    out.push_back({"mg::residual_over_den" + sfx, cells, s_rd, w * cells * (dim + 4)});
    const double s_restrict = perf::time_median([&] { mg::restrict_cells(t, r, xc); });
    out.push_back({"mg::restrict_cells" + sfx, cells, s_restrict, w * (cells + coarse)});
    const double s_prolong = perf::time_median([&] { mg::prolong_add(t, xc, mc, x, mask); });
    out.push_back({"mg::prolong_add" + sfx, cells, s_prolong, w * (3 * cells + 2 * coarse)});
  }
  return out;
}

const perf::KernelRegistrar reg("poisson", bench_poisson);

}  // namespace
