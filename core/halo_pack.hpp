// Packing of an index box of a 3D field into a flat buffer and back, the
// device half of halo exchange and gather/scatter.
//
// The box is a Range3 in the field's storage indices; the buffer holds its
// values x fastest: buf[(i - lo0) + e0 ((j - lo1) + e1 (k - lo2))], the same
// order as the global arrays of core/gather.hpp. Both run on the default
// execution space; callers fence before handing the buffer to MPI.
#pragma once

#include "core/range.hpp"

namespace drum::halo {

// Linear position of (i, j, k) inside box b, x fastest.
KOKKOS_INLINE_FUNCTION long box_offset(const Range3& b, int i, int j, int k) {
  return long(i - b.lo[0]) + long(b.extent(0)) * (long(j - b.lo[1]) + long(b.extent(1)) * long(k - b.lo[2]));
}

// buf[0, box.size()) = field(box). The buffer may be longer than the box.
void pack_box(const View3<Real>& field, const Range3& box, const View1<Real>& buf);
// field(box) = buf[0, box.size()).
void unpack_box(const View3<Real>& field, const Range3& box, const View1<Real>& buf);

// True if every index of box lies inside the storage of field.
bool box_inside(const View3<Real>& field, const Range3& box);

}  // namespace drum::halo
