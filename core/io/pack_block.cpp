// Box packing kernels for I/O (see pack_block.hpp).
#include "core/io/pack_block.hpp"

#include "core/par_for.hpp"

namespace drum::io {

void pack_box(const ScalarField& f, const Range3& box, View1<Real> buf) {
  const int lo0 = box.lo[0], lo1 = box.lo[1], lo2 = box.lo[2];
  const long n0 = box.extent(0), n1 = box.extent(1);
  par_for("io::pack_box", box, KOKKOS_LAMBDA(const int i, const int j, const int k) {
    buf((i - lo0) + n0 * ((j - lo1) + n1 * (k - lo2))) = f(i, j, k);
  });
}

void unpack_box(const View1<Real>& buf, const Range3& box, ScalarField f) {
  const int lo0 = box.lo[0], lo1 = box.lo[1], lo2 = box.lo[2];
  const long n0 = box.extent(0), n1 = box.extent(1);
  par_for("io::unpack_box", box, KOKKOS_LAMBDA(const int i, const int j, const int k) {
    f(i, j, k) = buf((i - lo0) + n0 * ((j - lo1) + n1 * (k - lo2)));
  });
}

void pack_cell_velocity(const FaceField& u, const Grid& g, View1<Real> buf) {
  const Range3 box = g.cells();
  const int lo0 = box.lo[0], lo1 = box.lo[1], lo2 = box.lo[2];
  const long n0 = box.extent(0), n1 = box.extent(1);
  const ScalarField ux = u[0], uy = u[1];
  const ScalarField uz = g.dim == 3 ? u[2] : ScalarField();
  const bool three_d = g.dim == 3;
  par_for("io::pack_cell_velocity", box, KOKKOS_LAMBDA(const int i, const int j, const int k) {
    const long c = 3 * ((i - lo0) + n0 * ((j - lo1) + n1 * (k - lo2)));
    buf(c + 0) = Real(0.5) * (ux(i, j, k) + ux(i + 1, j, k));
    buf(c + 1) = Real(0.5) * (uy(i, j, k) + uy(i, j + 1, k));
    buf(c + 2) = three_d ? Real(0.5) * (uz(i, j, k) + uz(i, j, k + 1)) : Real(0);
  });
}

}  // namespace drum::io
