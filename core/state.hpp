// The solution state of a run: what a checkpoint holds and a restart needs.
//
//   alpha  granular volume fraction, cell centres (0 air, 1 grains)
//   c      species-1 concentration inside the granular phase, cell centres;
//          allocated only for bi-disperse scenes (empty View otherwise)
//   p      total pressure, cell centres (air at ~0)
//   u      velocity on the faces (u on x faces, v on y faces, w on z faces)
#pragma once

#include "core/fields.hpp"

namespace drum {

struct State {
  ScalarField alpha;
  ScalarField c;
  ScalarField p;
  FaceField u;
  Real t = 0;
  long step = 0;

  bool bidisperse() const { return c.size() > 0; }
};

inline State make_state(const Grid& g, bool bidisperse) {
  State s;
  s.alpha = make_cell_field(g, "alpha");
  if (bidisperse) s.c = make_cell_field(g, "c");
  s.p = make_cell_field(g, "p");
  s.u = FaceField(g, "u");
  return s;
}

}  // namespace drum
