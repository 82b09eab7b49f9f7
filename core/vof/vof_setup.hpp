// Set-up helpers of the VoF verification cases and tests (host side, run
// once): volume fractions of a shape given by a level set, face velocities
// from a stream function, and error norms against a reference field.
//
// Fractions: each cell is cut into sub^d sub-cells; in each the level set
// phi (< 0 inside) is replaced by its tangent plane and the sub-cell's
// fraction is the exact PLIC volume of that plane (plic_point.hpp), so the
// error is O(curvature (h/sub)^3) per sub-cell, far below any scheme error.
// Velocities: u = d psi / dy, v = -d psi / dx as differences of psi at the
// vertices (2D), so the discrete divergence vanishes to round-off
// (Basilisk's reversed.c does the same).
#pragma once

#include <functional>

#include "core/decomposition.hpp"

namespace drum::vof {

using LevelSet = std::function<Real(Real x, Real y, Real z)>;
using StreamFunction = std::function<Real(Real x, Real y)>;

// alpha on the interior cells of this block (ghosts untouched).
void init_fraction(const Grid& g, const ScalarField& alpha, const LevelSet& phi, int sub = 8);

// 2D face velocities of this block, ghost faces included.
void stream_velocity(const Grid& g, FaceField& u, const StreamFunction& psi);

// u = s * u0, component by component (time-periodic prescribed fields).
void scale_velocity(const Grid& g, const FaceField& u0, Real s, FaceField& u);

struct FractionError {
  Real l1 = 0, l2 = 0, max = 0;  // sum |e| h^d, sqrt(sum e^2 h^d), max |e|
};
FractionError fraction_error(const Decomposition& dec, const ScalarField& alpha, const ScalarField& ref);

}  // namespace drum::vof

namespace drum {
struct CutCellGeometry;
struct DrumShape;
}  // namespace drum

namespace drum::vof {

// Rigid rotation Omega about the drum axis on the cut-cell grid (2D): the
// flux through the open part of every face is the difference of the stream
// function psi = -Omega r^2 / 2 between its ends, psi_wall on the wall (a
// streamline), so sum_f a_f u_f h = 0 in every open cell to round-off. The
// ends of faces dropped by the geometry (aperture 0 next to a closed cell)
// are given psi_wall too, which keeps the sums closed there.
void drum_rotation_velocity(const Grid& g, const CutCellGeometry& geo, const DrumShape& shape, Real omega,
                            FaceField& u);

}  // namespace drum::vof
