// drum_perf: kernel microbenchmarks against the measured STREAM bandwidth,
// and the POISSON.md pressure benchmark (INTERFACE.md).
//
//   drum_perf [--json] [--filter NAME] [--cells N]
//   drum_perf poisson --dim 2|3 --n N [--cut 0|1] [--tilt DEG] [--ratio R] [--tol T]
#include <mpi.h>

#include <CLI/CLI.hpp>
#include <Kokkos_Core.hpp>
#include <cstdio>
#include <fmt/format.h>

#include "core/build_info.hpp"
#include "core/mpi_environment.hpp"
#include "perf/kernel_bench.hpp"
#include "perf/perf_poisson.hpp"

namespace {

int run_kernels(bool json, const std::string& filter, int cells) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const double stream = drum::perf::stream_triad_gbps();
  if (rank == 0) {
    if (json)
      std::printf("{\"kernel\": \"stream::triad\", \"cells\": %ld, \"stream_gbps\": %.3f, \"backend\": \"%s\", "
                  "\"kokkos\": \"%s\", \"build\": \"%s\"}\n",
                  1L << 25, stream, drum::backend_name().c_str(), drum::kokkos_version().c_str(),
                  drum::build_type().c_str());
    else
      std::printf("STREAM triad: %.2f GB/s (%s, Kokkos %s, %s)\n", stream, drum::backend_name().c_str(),
                  drum::kokkos_version().c_str(), drum::build_type().c_str());
  }
  for (const auto& [name, bench] : drum::perf::kernel_registry()) {
    // A filter that names a benchmark (or one of its area:: prefixes, e.g.
    // "halo" or "viscous::apply") runs that benchmark alone (mpirun -np 2
    // --filter halo); any other filter runs all and keeps the matching lines.
    bool named = false;
    for (const auto& [other, unused] : drum::perf::kernel_registry())
      named = named || filter == other || filter.rfind(other + "::", 0) == 0;
    if (named && filter != name && filter.rfind(name + "::", 0) != 0) continue;
    drum::perf::BenchContext ctx;
    ctx.cells = cells;
    for (const auto& r : bench(ctx)) {
      if (!filter.empty() && name.find(filter) == std::string::npos && r.kernel.find(filter) == std::string::npos)
        continue;
      const double gbps = r.bytes / r.seconds / 1e9;
      if (rank != 0) continue;
      const std::string& note = r.note;
      if (json)
        std::printf("{\"kernel\": \"%s\", \"cells\": %ld, \"seconds\": %.6e, \"bytes\": %.6e, \"gbps\": %.3f, "
                    "\"stream_gbps\": %.3f, \"fraction\": %.3f, \"backend\": \"%s\", \"kokkos\": \"%s\"%s%s%s}\n",
                    r.kernel.c_str(), r.cells, r.seconds, r.bytes, gbps, stream, gbps / stream,
                    drum::backend_name().c_str(), drum::kokkos_version().c_str(), note.empty() ? "" : ", \"note\": \"",
                    note.c_str(), note.empty() ? "" : "\"");
      else
        std::printf("%-32s %10ld cells %10.3e s %8.2f GB/s  %5.1f %% of STREAM\n", r.kernel.c_str(), r.cells,
                    r.seconds, gbps, 100 * gbps / stream);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  drum::prepare_mpi_environment();
  MPI_Init(&argc, &argv);
  int rc = 0;
  {
    CLI::App app{"drum_perf: kernel microbenchmarks and the pressure-Poisson benchmark"};
    bool json = false;
    std::string filter;
    int cells = 0;
    app.add_flag("--json", json, "one JSON object per line");
    app.add_option("--filter", filter, "only benchmarks/kernels whose name contains NAME");
    app.add_option("--cells", cells, "cells across the domain")->check(CLI::Range(8, 100000));
    drum::perf::PoissonBenchOptions po;
    int cut = 0;
    auto* pois = app.add_subcommand("poisson", "the POISSON.md benchmark (drum pressure solve)");
    pois->add_option("--dim", po.spec.dim, "2 or 3")->check(CLI::IsMember({2, 3}));
    pois->add_option("--n", po.spec.n, "cells across the diameter")->required()->check(CLI::Range(8, 100000));
    pois->add_option("--cut", cut, "1: exact cut cells, 0: staircase")->check(CLI::IsMember({0, 1}));
    pois->add_option("--tilt", po.spec.tilt_deg, "free-surface tilt in degrees")->check(CLI::Range(-89.0, 89.0));
    pois->add_option("--ratio", po.ratio, "density ratio (1230 = 1476/1.2)")->check(CLI::PositiveNumber);
    pois->add_option("--tol", po.tol, "relative residual")->check(CLI::Range(1e-14, 1e-1));
    pois->add_option("--nrep", po.nrep, "timed solves (best reported)")->check(CLI::Range(1, 100));
    pois->add_option("--cycle", po.cycle, "V, W or F")->check(CLI::IsMember({"V", "W", "F"}));
    pois->add_option("--nu", po.nu, "pre- and post-smoothing sweeps")->check(CLI::Range(1, 8));
    pois->add_option("--post", po.post, "post-smoothing sweeps (default: --nu)")->check(CLI::Range(0, 8));
    pois->add_option("--od", po.od, "transfers: 1 operator-dependent (R = P^T), 2 same with mean R, 0 linear")
        ->check(CLI::IsMember({0, 1, 2}));
    pois->add_option("--huge", po.huge, "1: hierarchy on transparent huge pages (the solver's default), 0: not")
        ->check(CLI::IsMember({0, 1}));
    pois->add_flag("--json", json, "one JSON object per line");
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      int rank = 0;
      MPI_Comm_rank(MPI_COMM_WORLD, &rank);
      if (e.get_exit_code() == 0) {
        if (rank == 0) app.exit(e);
      } else if (rank == 0) {
        std::fprintf(stderr, "drum_perf: %s\n", e.what());
      }
      MPI_Finalize();
      return e.get_exit_code() == 0 ? 0 : 2;
    }
    po.spec.cut = cut == 1;
    Kokkos::initialize(argc, argv);
    {
      if (*pois)
        rc = drum::perf::run_poisson_benchmark(po, json, MPI_COMM_WORLD);
      else
        rc = run_kernels(json, filter, cells);
    }
    Kokkos::finalize();
  }
  MPI_Finalize();
  return rc;
}
