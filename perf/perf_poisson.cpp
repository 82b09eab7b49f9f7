// The `poisson` subcommand of drum_perf (perf_poisson.hpp).
#include "perf/perf_poisson.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/build_info.hpp"
#include "core/fields.hpp"

namespace drum::perf {

namespace {

pressure::CycleType parse_cycle(const std::string& s) {
  if (s == "W") return pressure::CycleType::W;
  if (s == "F") return pressure::CycleType::F;
  return pressure::CycleType::V;
}

// The solution gathered on rank 0 as a dense interior array.
std::vector<double> gather_solution(const Decomposition& dec, const Grid& global, const ScalarField& p) {
  const pressure::LevelComm lc(dec);
  const pressure::Agglomeration agg(lc, dec.local_grid(), global);
  ScalarField root = lc.rank() == 0 ? make_cell_field(global, "perf::p_root") : ScalarField();
  agg.gather(p, root, -1);
  std::vector<double> out;
  if (lc.rank() != 0) return out;
  auto r_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), root);
  const Int3 n = global.n_global, ng = global.ng;
  out.resize(std::size_t(n[0]) * n[1] * n[2]);
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) out[i + std::size_t(n[0]) * (j + std::size_t(n[1]) * k)] = r_h(i + ng[0], j + ng[1], k + ng[2]);
  return out;
}

}  // namespace

int run_poisson_benchmark(const PoissonBenchOptions& o, bool json, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  pressure::BenchmarkSpec spec = o.spec;
  spec.rho_light = 1.2;
  spec.rho_heavy = o.ratio == 1230 ? 1476.0 : o.ratio * 1.2;
  const pressure::Benchmark bm(spec);
  pressure::BoxBoundary bc;  // walls everywhere: the disc and the 3D end planes
  const Decomposition dec(comm, bm.global, {{0, 0, 0}}, {{size, 1, 1}});  // x slabs (§7)
  const Grid& g = dec.local_grid();
  const auto metric = bm.metric(dec);
  ScalarField rho = make_cell_field(g, "perf::rho"), rhs = make_cell_field(g, "perf::rhs");
  ScalarField p = make_cell_field(g, "perf::p");
  pressure::fill_benchmark_fields(bm, g, metric, rho, rhs);

  pressure::MgOptions opt;
  opt.tol = o.tol * 0.999;  // the pinned system's ||b|| lacks the pinned cell's entry
  opt.cycle = parse_cycle(o.cycle);
  opt.pre_smooth = opt.post_smooth = o.nu;
  if (o.post >= 0) opt.post_smooth = o.post;
  opt.operator_dependent = o.od != 0;
  opt.transpose_restriction = o.od == 1;
  opt.krylov = o.krylov;
  opt.harmonic_faces = spec.harmonic;
  opt.huge_pages = o.huge != 0;
  MPI_Barrier(comm);
  Kokkos::Timer t_setup;
  pressure::PoissonSolver solver(dec, metric, bc, opt);
  const double hierarchy_s = t_setup.seconds();
  Kokkos::Timer t_coef;
  solver.set_density(rho);
  Kokkos::fence();
  const double coef_s = t_coef.seconds();
  MPI_Barrier(comm);
  const double setup_s = t_setup.seconds();

  double best = 1e300, cold = 0;
  pressure::SolveStats st;
  for (int r = 0; r < std::max(1, o.nrep); ++r) {
    Kokkos::deep_copy(p, 0.0);
    MPI_Barrier(comm);
    Kokkos::Timer t;
    st = solver.solve(rhs, p);
    Kokkos::fence();
    MPI_Barrier(comm);
    const double s = t.seconds();
    if (r == 0) cold = s;
    best = std::min(best, s);
  }
  const std::vector<double> p_all = gather_solution(dec, bm.global, p);
  if (rank != 0) return 0;
  const pressure::BenchmarkCheck chk = pressure::reference_check(bm, p_all);
  const std::string line = fmt::format(
      "{{\"n\": {}, \"dim\": {}, \"cut\": {}, \"tilt\": {}, \"ratio\": {}, \"iterations\": {}, \"setup_s\": {:.6f}, "
      "\"solve_s\": {:.6f}, \"residual\": {:.6e}, \"p_l2\": {:.10e}, \"hierarchy_s\": {:.6f}, \"coefficients_s\": {:.6f}, "
      "\"cold_first_solve_s\": {:.6f}, \"solver_residual\": {:.6e}, \"levels\": {}, \"open_cells\": {}, \"b_norm\": {:.15e}, "
      "\"cycle\": \"{}\", \"nu\": {}, \"post\": {}, \"od\": {}, \"huge\": {}, \"ranks\": {}, \"backend\": \"{}\", \"kokkos\": \"{}\", \"build\": \"{}\"}}",
      spec.n, spec.dim, spec.cut ? 1 : 0, spec.tilt_deg, o.ratio, st.iterations, setup_s, best, chk.relres, chk.p_l2,
      hierarchy_s, coef_s, cold, st.final_residual, solver.levels(), chk.open_cells, chk.b_norm, o.cycle, o.nu, opt.post_smooth, o.od, o.huge, size,
      backend_name(), kokkos_version(), build_type());
  if (json) {
    std::printf("%s\n", line.c_str());
  } else {
    std::printf("poisson %dD N=%d cut=%d tilt=%g ratio=%g: %d iterations, setup %.4f s, solve %.4f s, "
                "residual %.3e, p_l2 %.10e (%d levels, %d ranks)\n",
                spec.dim, spec.n, spec.cut ? 1 : 0, spec.tilt_deg, o.ratio, st.iterations, setup_s, best, chk.relres,
                chk.p_l2, solver.levels(), size);
  }
  return 0;
}

}  // namespace drum::perf
