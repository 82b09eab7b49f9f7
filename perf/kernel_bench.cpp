// Registry storage and the STREAM triad (kernel_bench.hpp).
#include "perf/kernel_bench.hpp"

#include "core/types.hpp"

namespace drum::perf {

std::vector<std::pair<std::string, KernelBench>>& kernel_registry() {
  static std::vector<std::pair<std::string, KernelBench>> reg;
  return reg;
}

double stream_triad_gbps(long n) {
  View1<Real> a("stream::a", n), b("stream::b", n), c("stream::c", n);
  Kokkos::deep_copy(b, 1.0);
  Kokkos::deep_copy(c, 2.0);
  const Real s = 3.0;
  const double t = time_median(
      [&] {
        Kokkos::parallel_for(
            "perf::stream_triad", Kokkos::RangePolicy<ExecSpace>(0, n),
            KOKKOS_LAMBDA(const long i) { a(i) = b(i) + s * c(i); });
      },
      9, 2);
  return 3.0 * 8.0 * double(n) / t / 1e9;
}

}  // namespace drum::perf
