// Copy between a box of a device View3 and a contiguous buffer, for I/O.
//
// The buffer is ordered x fastest, then y, then z: exactly the C order of an
// HDF5 dataset of shape (nz, ny, nx), so a rank's hyperslab is one
// contiguous block. Packing runs as a kernel on the default execution
// space; the caller mirrors the buffer to the host (setup / I/O only).
#pragma once

#include "core/fields.hpp"

namespace drum::io {

// buf(i' + n0 (j' + n1 k')) = f(lo + (i', j', k')) over the box.
void pack_box(const ScalarField& f, const Range3& box, View1<Real> buf);
// The reverse: f(lo + (i', j', k')) = buf(...).
void unpack_box(const View1<Real>& buf, const Range3& box, ScalarField f);

// Cell-centred velocity of the interior cells of g, averaged from the two
// faces of each family: buf(a + 3 (i' + nx (j' + ny k'))) = u_a at the
// centre; the z component is 0 in 2D. Shape (nz, ny, nx, 3) in C order.
void pack_cell_velocity(const FaceField& u, const Grid& g, View1<Real> buf);

}  // namespace drum::io
