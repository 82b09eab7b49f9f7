// Shims so that the same code builds against Kokkos 3.4 (Debian) and 4.x.
//   - math functions moved from Kokkos::Experimental:: to Kokkos:: in 3.7/4.0
//   - Kokkos::Profiling::ScopedRegion exists only from 4.1
#pragma once

#include <Kokkos_Core.hpp>

#include <string>

#if KOKKOS_VERSION >= 30700
#define DRUM_KOKKOS_MATH_NS Kokkos
#else
#define DRUM_KOKKOS_MATH_NS Kokkos::Experimental
#endif

namespace drum::kmath {
using DRUM_KOKKOS_MATH_NS::acos;
using DRUM_KOKKOS_MATH_NS::asin;
using DRUM_KOKKOS_MATH_NS::atan2;
using DRUM_KOKKOS_MATH_NS::cbrt;
using DRUM_KOKKOS_MATH_NS::cos;
using DRUM_KOKKOS_MATH_NS::exp;
using DRUM_KOKKOS_MATH_NS::fabs;
using DRUM_KOKKOS_MATH_NS::floor;
using DRUM_KOKKOS_MATH_NS::ceil;
using DRUM_KOKKOS_MATH_NS::hypot;
using DRUM_KOKKOS_MATH_NS::isinf;
using DRUM_KOKKOS_MATH_NS::isfinite;
using DRUM_KOKKOS_MATH_NS::isnan;
using DRUM_KOKKOS_MATH_NS::log;
using DRUM_KOKKOS_MATH_NS::pow;
using DRUM_KOKKOS_MATH_NS::sin;
using DRUM_KOKKOS_MATH_NS::sqrt;

template <class T>
KOKKOS_INLINE_FUNCTION constexpr T min(T a, T b) { return a < b ? a : b; }
template <class T>
KOKKOS_INLINE_FUNCTION constexpr T max(T a, T b) { return a < b ? b : a; }
template <class T>
KOKKOS_INLINE_FUNCTION constexpr T clamp(T x, T lo, T hi) { return x < lo ? lo : (hi < x ? hi : x); }
}  // namespace drum::kmath

namespace drum {

// RAII profiling region, named "area::what" (shows in Kokkos tools).
class ScopedRegion {
 public:
  explicit ScopedRegion(const std::string& name) { Kokkos::Profiling::pushRegion(name); }
  ~ScopedRegion() { Kokkos::Profiling::popRegion(); }
  ScopedRegion(const ScopedRegion&) = delete;
  ScopedRegion& operator=(const ScopedRegion&) = delete;
};

}  // namespace drum
