#include "core/viscous/global_dot.hpp"

#include "core/repro_sum.hpp"

namespace drum::viscous {

Real global_dot(const Decomposition& d, const Grid& g, const FaceField& a, const FaceField& b) {
  // One term per cell: its (up to) three lower faces, added in a fixed order.
  const ScalarField a0 = a[0], a1 = a[1], b0 = b[0], b1 = b[1];
  const ScalarField a2 = g.dim > 2 ? a[2] : a[0], b2 = g.dim > 2 ? b[2] : b[0];
  const bool three = g.dim > 2;
  return repro::sum(d, "viscous::global_dot", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) {
    const Real s = a0(i, j, k) * b0(i, j, k) + a1(i, j, k) * b1(i, j, k);
    return three ? s + a2(i, j, k) * b2(i, j, k) : s;
  });
}

}  // namespace drum::viscous
