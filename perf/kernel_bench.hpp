// drum_perf kernel-benchmark registry, timing helpers and STREAM triad.
//
// How to add kernel lines (e.g. perf/bench_vof.cpp): perf/*.cpp are compiled
// straight into the drum_perf executable, so a file-scope registrar works:
//
//   #include "perf/kernel_bench.hpp"
//   namespace {
//   std::vector<drum::perf::KernelResult> bench_vof(const drum::perf::BenchContext& ctx) {
//     ... build fields for ctx.cells cells across (ctx.dim) ...
//     double s = drum::perf::time_median([&] { my_launch(...); });  // fenced, warmed up
//     return {{"vof::advect_sweep", cells, s, compulsory_bytes}};
//   }
//   const drum::perf::KernelRegistrar reg("vof", bench_vof);
//   }
//
// drum_perf then prints every result as a kernel line with gbps = bytes /
// seconds and fraction = gbps / stream_gbps, the STREAM-triad bandwidth
// measured in the same run (INTERFACE.md). `--filter NAME` keeps the
// benchmarks and kernels whose name contains NAME. Benchmarks never assert.
#pragma once

#include <Kokkos_Core.hpp>

#include <algorithm>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace drum::perf {

struct BenchContext {
  int cells = 0;  // cells across the domain (--cells), 0: each benchmark's default
  int dim = 2;    // 2 or 3 (each benchmark may run both)
};

struct KernelResult {
  std::string kernel;  // "area::kernel"
  long cells = 0;
  double seconds = 0;  // median of several fenced runs
  double bytes = 0;    // compulsory memory traffic of one run
  std::string note = {};  // why the line sits where it does (drum_perf --json "note"); empty: none
};

using KernelBench = std::function<std::vector<KernelResult>(const BenchContext&)>;

std::vector<std::pair<std::string, KernelBench>>& kernel_registry();

struct KernelRegistrar {
  KernelRegistrar(const std::string& name, KernelBench f) { kernel_registry().emplace_back(name, std::move(f)); }
};

// Median wall time of f over `reps` runs after `warmup` runs, fenced.
template <class F>
double time_median(F&& f, int reps = 7, int warmup = 2) {
  for (int w = 0; w < warmup; ++w) f();
  Kokkos::fence();
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    Kokkos::Timer timer;
    f();
    Kokkos::fence();
    t.push_back(timer.seconds());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// STREAM triad a = b + s c on n doubles per array (Kokkos kernel on the
// default execution space): GB/s counting 3 x 8 bytes per element.
double stream_triad_gbps(long n = 1L << 25);

}  // namespace drum::perf
