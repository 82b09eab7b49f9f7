// What this binary was built with: reported in summary.json and drum_perf.
#pragma once

#include <string>

namespace drum {

std::string backend_name();     // Kokkos default execution space, e.g. "Serial", "OpenMP", "Cuda"
std::string kokkos_version();   // "3.4.1"
std::string build_type();       // CMAKE_BUILD_TYPE

}  // namespace drum
