// Huge-page placement of the hierarchy's fields (level_fields.hpp).
#include "core/pressure/level_fields.hpp"

#include <cstdint>
#include <type_traits>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace drum::pressure {

ScalarField LevelFields::cell(const Grid& g, const std::string& label) {
  return make(label, g.extent(0), g.extent(1), g.extent(2));
}

ScalarField LevelFields::face(const Grid& g, int f, const std::string& label) {
  return make(label, g.face_extent(f, 0), g.face_extent(f, 1), g.face_extent(f, 2));
}

ScalarField LevelFields::make(const std::string& label, int n0, int n1, int n2) {
#if defined(__linux__)
  if constexpr (std::is_same<ScalarField::memory_space, Kokkos::HostSpace>::value) {
    constexpr std::size_t page = std::size_t(2) << 20;
    const std::size_t bytes = std::size_t(n0) * n1 * n2 * sizeof(Real);
    // Small fields stay on 4 KiB pages: a huge page would zero and hold 2 MiB for them.
    if (huge_ && bytes >= page / 2) {
      View1<Real> block(Kokkos::view_alloc(Kokkos::WithoutInitializing, label), (bytes + 2 * page) / sizeof(Real) + 1);
      const std::uintptr_t a = (reinterpret_cast<std::uintptr_t>(block.data()) + page - 1) & ~std::uintptr_t(page - 1);
      madvise(reinterpret_cast<void*>(a), (bytes + page - 1) & ~(page - 1), MADV_HUGEPAGE);  // a hint: failure is harmless
      ScalarField v(reinterpret_cast<Real*>(a), n0, n1, n2);
      Kokkos::deep_copy(v, Real(0));  // the first touch, on the advised pages
      blocks_.push_back(block);
      return v;
    }
  }
#endif
  return ScalarField(label, n0, n1, n2);
}

}  // namespace drum::pressure
