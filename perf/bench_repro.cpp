// Kernel lines of the reproducible sums (core/repro_sum.hpp) with the
// shapes of the pressure CG's: a dot of two fields (scale pass + words
// pass), the same dot with the maxima already known (sums_scaled, the pass
// after apply_dot / cg_update), and the projection's five sums of four
// fields; a plain (order-dependent) Kokkos sum for reference. Compulsory
// bytes, 8 per double: every field read once, although the two-pass sums
// read them twice (their fraction shows the second pass).
#include "core/fields.hpp"
#include "core/repro_sum.hpp"
#include "kernels/multigrid/multigrid_ops.hpp"
#include "perf/kernel_bench.hpp"

namespace {

using namespace drum;

std::vector<perf::KernelResult> bench_repro(const perf::BenchContext& ctx) {
  std::vector<perf::KernelResult> out;
  for (int dim : {2, 3}) {
    const int n = ctx.cells > 0 ? ctx.cells : (dim == 2 ? 1024 : 128);
    const Grid g = make_global_grid(dim, {{n, n, dim == 3 ? n : 1}}, 1.0 / n, {{0, 0, 0}}, 1);
    ScalarField a = make_cell_field(g, "bench::a"), b = make_cell_field(g, "bench::b"), c = make_cell_field(g, "bench::c"),
                m = make_cell_field(g, "bench::m");
    // values of mixed sign and size (a sum's cost does not depend on them,
    // but they keep every word busy)
    const Range3 all = g.cells();
    par_for("bench::fill", all, KOKKOS_LAMBDA(int i, int j, int k) {
      const Real s = Real((i * 7 + j * 13 + k * 3) % 17) - 8;
      a(i, j, k) = s * 1.25e-3 + 1e-9 * i;
      b(i, j, k) = 1 / (s + 8.5);
      c(i, j, k) = s * s;
      m(i, j, k) = (i + j) % 5 ? 1 : 0;
    });
    const long cells = g.interior_cells();
    const double w = 8.0;
    const std::string sfx = dim == 2 ? "_2d" : "_3d";
    const repro::LocalComm self;
    auto dot = KOKKOS_LAMBDA(int i, int j, int k, Real* t) { t[0] = a(i, j, k) * b(i, j, k); };
    Real sink = 0;
    const double s_plain = perf::time_median([&] {
      sink += par_sum("bench::plain_dot", all, KOKKOS_LAMBDA(int i, int j, int k) { return a(i, j, k) * b(i, j, k); });
    });
    out.push_back({"repro::plain_dot" + sfx, cells, s_plain, w * cells * 2, "order-dependent Kokkos sum, for reference"});
    const double s_dot = perf::time_median([&] {
      Real o[1];
      repro::sums<1>(self, "bench::repro_dot", all, dot, o);
      sink += o[0];
    });
    out.push_back({"repro::dot" + sfx, cells, s_dot, w * cells * 2, "scale pass + words pass"});
    repro::MaxAbs<1> mx;
    par_reduce(
        "bench::max", all,
        KOKKOS_LAMBDA(int i, int j, int k, repro::MaxAbs<1>& acc) { acc.add(0, a(i, j, k) * b(i, j, k)); },
        repro::Join<repro::MaxAbs<1>>(mx));
    const double s_scaled = perf::time_median([&] {
      Real o[1];
      repro::sums_scaled<1>(self, "bench::repro_dot_scaled", all, dot, mx, o);
      sink += o[0];
    });
    out.push_back({"repro::dot_scaled" + sfx, cells, s_scaled, w * cells * 2, "words pass alone"});
    const double s_five = perf::time_median([&] {
      Real o[5];
      repro::sums<5>(self, "bench::repro_sums5", all, mg::CgSumTerms{a, c, b, m}, o);
      sink += o[0];
    });
    out.push_back({"repro::cg_sums5" + sfx, cells, s_five, w * cells * 4, "the CG projection's shape; scale pass + words pass"});
    if (sink == 12345.678) out.back().note += " ";  // keep the sums alive
  }
  return out;
}

const perf::KernelRegistrar reg("repro", bench_repro);

}  // namespace
