// Velocity and alpha sampled along a line by bilinear interpolation of the
// MAC faces (diagnostics_point.hpp, sample_face).
#include "core/par_for.hpp"
#include "kernels/diagnostics/diagnostics_ops.hpp"

namespace drum::diag {

void sample_line(const Grid& g, const FaceField& u, const ScalarField* aperture, const ScalarField& alpha,
                 const SampleLine& line, const View2R& out) {
  const ScalarField ux = u[0], uy = u[1], ax = aperture[0], ay = aperture[1];
  par_for("diagnostics::sample_line", range_1d(line.count), KOKKOS_LAMBDA(const int m, const int, const int) {
    for (int v = 0; v < kSampleVars; ++v) out(m, v) = 0;
    const Real x = line.x0 + Real(m) * line.dx, y = line.y0 + Real(m) * line.dy;
    const int gk = line.gk0 + m * line.dk;
    const int gi = int(kmath::floor((x - g.origin[0]) / g.h)), gj = int(kmath::floor((y - g.origin[1]) / g.h));
    const int i = gi - g.offset[0] + g.ng[0], j = gj - g.offset[1] + g.ng[1], k = gk - g.offset[2] + g.ng[2];
    const Range3 own = g.cells();
    if (!own.contains(i, j, k)) return;
    bool valid = true;
    out(m, kSampleU) = sample_face(g, ux, ax, 0, x, y, k, valid);
    out(m, kSampleV) = sample_face(g, uy, ay, 1, x, y, k, valid);
    out(m, kSampleAlpha) = alpha(i, j, k);
    out(m, kSampleOwned) = 1;
    out(m, kSampleValid) = valid ? 1 : 0;
  });
}

}  // namespace drum::diag
