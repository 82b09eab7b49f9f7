// Pack/unpack kernels of core/halo_pack.hpp.
#include "core/halo_pack.hpp"

#include "core/par_for.hpp"

namespace drum::halo {

void pack_box(const View3<Real>& field, const Range3& box, const View1<Real>& buf) {
  const View3<Real> f = field;
  const View1<Real> b = buf;
  const Range3 r = box;
  par_for("halo::pack", r, KOKKOS_LAMBDA(const int i, const int j, const int k) {
    b(box_offset(r, i, j, k)) = f(i, j, k);
  });
}

void unpack_box(const View3<Real>& field, const Range3& box, const View1<Real>& buf) {
  const View3<Real> f = field;
  const View1<Real> b = buf;
  const Range3 r = box;
  par_for("halo::unpack", r, KOKKOS_LAMBDA(const int i, const int j, const int k) {
    f(i, j, k) = b(box_offset(r, i, j, k));
  });
}

bool box_inside(const View3<Real>& field, const Range3& box) {
  for (int a = 0; a < 3; ++a)
    if (box.lo[a] < 0 || box.hi[a] > int(field.extent(a))) return false;
  return true;
}

}  // namespace drum::halo
