#include "core/build_info.hpp"

#include <Kokkos_Core.hpp>

#include <fmt/format.h>

namespace drum {

std::string backend_name() { return Kokkos::DefaultExecutionSpace::name(); }

std::string kokkos_version() {
  return fmt::format("{}.{}.{}", KOKKOS_VERSION / 10000, KOKKOS_VERSION / 100 % 100, KOKKOS_VERSION % 100);
}

std::string build_type() {
#ifdef DRUM_BUILD_TYPE
  return DRUM_BUILD_TYPE;
#else
  return "unknown";
#endif
}

}  // namespace drum
