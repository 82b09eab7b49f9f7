// Kernel lines of the geometric VoF (docs/vof.md) on a 2D and a 3D box:
// PLIC reconstruction and one split advection sweep, box metric (cut cells
// add kappa and apertures, not a different kernel). The field is a periodic
// array of spheres (about 10 % interface cells), so both the pure-cell and
// the PLIC paths run. Compulsory bytes, 8 per double (stencil reuse assumed
// perfect, as for a STREAM-like kernel):
//   reconstruct_plic  read alpha, write m (d components) and a
//   advect_sweep      read alpha, cc, u, m (d components), a; write alpha'
// Both are compute bound, far from STREAM (docs/vof.md "Kernel lines"): the
// json note of each line says why, with its flops per mixed cell.
#include <cmath>

#include "core/fields.hpp"
#include "core/vof/vof_setup.hpp"
#include "kernels/vof/advect_sweep.hpp"
#include "perf/kernel_bench.hpp"

namespace {

using namespace drum;

std::vector<perf::KernelResult> bench_vof(const perf::BenchContext& ctx) {
  std::vector<perf::KernelResult> out;
  for (int dim : {2, 3}) {
    const int n = ctx.cells > 0 ? ctx.cells : (dim == 2 ? 1024 : 128);
    const Real h = 1.0 / n;
    const Grid g = make_global_grid(dim, {{n, n, dim == 3 ? n : 1}}, h, {{0, 0, 0}}, 2);
    ScalarField alpha = make_cell_field(g, "bench::alpha"), an = make_cell_field(g, "bench::alpha_new"),
                cc = make_cell_field(g, "bench::cc");
    // Spheres of radius 6 h on a 16 h lattice: ~10 % of the cells cut.
    const Real L = 16 * h, R = 6 * h;
    vof::init_fraction(g, alpha, [=](Real x, Real y, Real z) {
      const Real dx = std::fmod(x, L) - L / 2, dy = std::fmod(y, L) - L / 2, dz = dim == 3 ? std::fmod(z, L) - L / 2 : 0;
      return std::sqrt(dx * dx + dy * dy + dz * dz) - R;
    }, 1);
    FaceField u(g, "bench::u");
    for (int f = 0; f < dim; ++f) Kokkos::deep_copy(u[f], 1.0);
    const vof::Plic plic = vof::make_plic(g);
    const long cells = g.interior_cells();
    const double w = 8.0;
    const std::string sfx = dim == 2 ? "_2d" : "_3d";
    Range3 r = g.cells();
    r.lo[0] -= 1;
    r.hi[0] += 1;
    const std::string rec_note = dim == 2 ?
        "compute bound: ELVIRA (6 candidate lines, each a 3x3 misfit of 9 closed-form fractions) and the LVIRA "
        "golden-section polish (~17 more misfits): ~6e3 flops per mixed cell against 32 compulsory bytes per cell" :
        "compute bound: mixed Youngs-centred (~3e2 flops), and where its 3-cell columns are not complete the 3D LVIRA "
        "Gauss-Newton polish (4 to 19 misfits of 26 closed-form cube fractions, ~1e4 flops) per mixed cell, "
        "against 40 compulsory bytes per cell";
    const std::string sweep_note =
        "two face fluxes per cell, each a slab fraction (closed-form sub-box volume, ~1e2 flops) where the donor "
        "is mixed; pure cells are a few loads: bound by the mixed cells' flops and the branches, not by bandwidth";
    const double s_rec = perf::time_median([&] { vof::reconstruct_plic(g, r, alpha, plic); });
    out.push_back({"vof::reconstruct_plic" + sfx, cells, s_rec, w * cells * (dim + 2), rec_note});
    vof::SweepFields sf;
    sf.alpha = alpha;
    sf.alpha_new = an;
    sf.cc = cc;
    sf.u = u[0];
    const Real dt = Real(0.4) * h;  // |u| dt / h = 0.4 (bounded regime)
    const double s_sweep = perf::time_median([&] { vof::advect_sweep(g, vof::BoxMetric{}, plic, sf, 0, dt); });
    out.push_back({"vof::advect_sweep" + sfx, cells, s_sweep, w * cells * (dim + 5), sweep_note});
  }
  return out;
}

const perf::KernelRegistrar reg("vof", bench_vof);

}  // namespace
