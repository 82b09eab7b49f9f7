// The drum's rigid rotation U = Omega x r as face values that are discretely
// divergence free in the cut cells, and the body-force potential Phi.
//
// A face value is the mean of U over the OPEN part of the face (the segment
// inside the disc), i.e. the flux a_f U_f h = psi(end) - psi(start) of the
// stream function psi = -Omega |r|^2 / 2, which is constant on the circle.
// Around any open cell the fluxes telescope to zero, so sum_f +-a_f U_f = 0
// to round-off in cut cells too (face-centre values of Omega x r miss by
// O(Omega h^2) there, and every projection would move a rigid rotation).
// Full faces get the face-centre value. The 3D cross-section is the same in
// every layer; U_z = 0.
#include "core/par_for.hpp"
#include "kernels/momentum/momentum_ops.hpp"

namespace drum::momentum {

void rigid_rotation(const Grid& g, const geom::DrumMetric& m, Real omega, const FaceField& U) {
  const Real oh = omega * g.h;
  for (int f = 0; f < g.dim; ++f) {
    const ScalarField uf = U[f];
    if (f == 2) {
      Kokkos::deep_copy(uf, Real(0));
      continue;
    }
    par_for("momentum::rigid_rotation", g.all_faces(f), KOKKOS_LAMBDA(int i, int j, int k) {
      (void)k;
      const int gi = g.global_index(0, i), gj = g.global_index(1, j);
      // Along the face: [t0, t1] at the fixed coordinate x (x faces) or y (y faces).
      const Real x = f == 0 ? m.X(gi) : m.Y(gj);
      const Real t0 = f == 0 ? m.Y(gj) : m.X(gi), t1 = f == 0 ? m.Y(gj + 1) : m.X(gi + 1);
      Real lo = t0, hi = t1;
      if (!geom::segment_ends(m.R, x, t0, t1, lo, hi)) { lo = t0; hi = t1; }
      const Real t = Real(0.5) * (lo + hi);  // mean of the linear U over the open segment
      uf(i, j, k) = f == 0 ? -oh * t : oh * t;
    });
  }
}

void body_potential(const Grid& g, const geom::DrumMetric& m, Real omega, Real gravity, const ScalarField& phi) {
  const Real h = g.h, w2 = omega * omega / 2;
  par_for("momentum::body_potential", g.all_cells(), KOKKOS_LAMBDA(int i, int j, int k) {
    const Real x = (m.X(g.global_index(0, i)) + Real(0.5)) * h, y = (m.Y(g.global_index(1, j)) + Real(0.5)) * h;
    phi(i, j, k) = -gravity * y + w2 * (x * x + y * y);
  });
}

}  // namespace drum::momentum
