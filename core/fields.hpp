// MAC field bundles: scalars at cell centres, one velocity component per
// face family, each View sized +1 along its own axis. A 2D bundle allocates
// no z component.
#pragma once

#include <string>

#include "core/grid.hpp"

namespace drum {

inline ScalarField make_cell_field(const Grid& g, const std::string& label) {
  return ScalarField(label, g.extent(0), g.extent(1), g.extent(2));
}

inline ScalarField make_face_field(const Grid& g, int f, const std::string& label) {
  return ScalarField(label, g.face_extent(f, 0), g.face_extent(f, 1), g.face_extent(f, 2));
}

// One staggered vector field (u on x faces, v on y faces, w on z faces).
struct FaceField {
  ScalarField comp[3];  // comp[2] is empty in 2D

  FaceField() = default;
  FaceField(const Grid& g, const std::string& label) {
    const char* names[3] = {"_x", "_y", "_z"};
    for (int f = 0; f < g.dim; ++f) comp[f] = make_face_field(g, f, label + names[f]);
  }
  ScalarField& operator[](int f) { return comp[f]; }
  const ScalarField& operator[](int f) const { return comp[f]; }
};

}  // namespace drum
