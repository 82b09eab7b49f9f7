// The one list of scene keys (INTERFACE.md, "Scene files (TOML) and their
// keys", plus [output] picture_interval and [init] motion).
//
// visit_scene_keys(scene, f) calls f(section, key, member, need, help) for
// every key, in canonical order; the member's C++ type (Real, int, bool,
// std::string) is the key's type. The loader fills a Scene with it, the
// canonical dump prints one with it, and scene_keys() derives the schema
// (unknown-key check, --set typing) from it, so the three cannot drift.
#pragma once

#include <string>
#include <type_traits>
#include <vector>

#include "core/scene/scene.hpp"

namespace drum {

enum class KeyType { number, integer, boolean, string };
enum class Need { required, optional };

template <class T>
constexpr KeyType key_type_of() {
  using U = std::remove_cv_t<T>;
  if constexpr (std::is_same_v<U, int>) return KeyType::integer;
  else if constexpr (std::is_same_v<U, bool>) return KeyType::boolean;
  else if constexpr (std::is_same_v<U, std::string>) return KeyType::string;
  else return KeyType::number;
}

// S is Scene or const Scene. [species2] is visited only when present.
// time.end and time.revs are both optional here; "exactly one" is checked
// by the loader.
template <class S, class F>
void visit_scene_keys(S& s, F&& f) {
  const Need req = Need::required, opt = Need::optional;
  f("", "name", s.name, opt, "scene name (default: the file name)");
  f("", "description", s.description, opt, "one line shown by `drum_kokkos scenes`");
  f("drum", "radius", s.drum.radius, req, "drum radius R [m]");
  f("drum", "length", s.drum.length, opt, "full drum length W [m] (required in 3D)");
  f("drum", "omega", s.drum.omega, req, "rotation rate [rad/s], > 0 counter-clockwise");
  f("drum", "fill", s.drum.fill, req, "bed fraction of the cross-section at rest");
  f("material", "rho_p", s.material.rho_p, req, "particle density [kg/m^3]");
  f("material", "d_p", s.material.d_p, req, "particle diameter [m]");
  f("material", "mu_s", s.material.mu_s, req, "static friction coefficient");
  f("material", "mu_2", s.material.mu_2, req, "limiting friction coefficient");
  f("material", "i0", s.material.i0, opt, "inertial number scale I_0");
  f("material", "phi", s.material.phi, opt, "solid fraction (rho_gp = phi rho_p)");
  f("material", "eta_max", s.material.eta_max, opt, "viscosity cap [Pa s]");
  f("rheology", "law", s.rheology.law, opt, "mu(I) curve: jfp or barker-gray (regularised below I_N)");
  f("air", "rho", s.air.rho, opt, "air density [kg/m^3]");
  f("air", "eta", s.air.eta, opt, "air viscosity [Pa s]");
  if (s.species2) {
    auto& b = *s.species2;
    f("species2", "rho_p", b.rho_p, req, "particle density of species 2 [kg/m^3]");
    f("species2", "d_p", b.d_p, req, "particle diameter of species 2 [m]");
    f("species2", "mu_s", b.mu_s, req, "static friction coefficient of species 2");
    f("species2", "mu_2", b.mu_2, req, "limiting friction coefficient of species 2");
  }
  f("grid", "dim", s.grid.dim, opt, "2 (cross-section) or 3 (half drum)");
  f("grid", "cells", s.grid.cells, req, "cells across the drum diameter");
  f("time", "end", s.time.end, opt, "simulated time [s] (or give revs)");
  f("time", "revs", s.time.revs, opt, "drum revolutions to simulate (or give end)");
  f("time", "co", s.time.co, opt, "Courant number");
  f("time", "co_alpha", s.time.co_alpha, opt, "Courant number over the faces beside alpha >= this (0: all faces)");
  f("time", "dt_max", s.time.dt_max, opt, "largest time step [s]");
  f("solver", "poisson_tol", s.solver.poisson_tol, opt, "relative residual of the pressure solve");
  f("solver", "viscous_tol", s.solver.viscous_tol, opt, "relative residual of the viscous solve");
  f("solver", "picard", s.solver.picard, opt, "extra Picard passes per step");
  f("solver", "vof_open_polygon", s.solver.vof_open_polygon, opt,
    "drum: the PLIC plane of a cut cell in its open polygon (default; false: the whole cell)");
  f("solver", "emptied_pressure", s.solver.emptied_pressure, opt,
    "p^n of cells the VoF step emptied: keep, reset (0), air (air at rest), scale or blend");
  f("solver", "emptied_blend_alpha", s.solver.emptied_blend_alpha, opt,
    "blend: cells ending above this alpha keep p^n (a_e, in (0, 1])");
  f("solver", "poisson_max_iterations", s.solver.poisson_max_iterations, opt,
    "most MG-CG iterations of the pressure solve");
  f("solver", "viscous_max_cycles", s.solver.viscous_max_cycles, opt, "most preconditioned cycles of the viscous solve");
  f("solver", "viscous_sweeps", s.solver.viscous_sweeps, opt, "pre- and post-smoothing sweeps of the viscous V-cycle");
  f("solver", "viscous_block_sweeps", s.solver.viscous_block_sweeps, opt,
    "corner (2D) / edge (3D) block passes at stiff faces, 0 = off");
  f("solver", "viscous_stiff_sweeps", s.solver.viscous_stiff_sweeps, opt, "extra sweeps on the stiff faces, 0 = off");
  f("solver", "viscous_restart", s.solver.viscous_restart, opt, "GMRES restart length of the viscous solve");
  f("solver", "viscous_odd_coarsening", s.solver.viscous_odd_coarsening, opt,
    "viscous multigrid: an odd count at a no-slip box end coarsens to ceil(n/2)");
  f("solver", "viscous_side_transfer", s.solver.viscous_side_transfer, opt,
    "viscous multigrid: transfers extrapolate across the box sides");
  f("solver", "viscous_plane_shear", s.solver.viscous_plane_shear, opt,
    "viscous stress: zero cross term of the shear on a box side's plane");
  f("solver", "viscous_scaled_guess", s.solver.viscous_scaled_guess, opt,
    "viscous solve: start from the multiple of the caller's deviation with the smallest residual");
  f("solver", "viscous_wall_layers", s.solver.viscous_wall_layers, opt,
    "viscous multigrid: width [cells] of the local-relaxation band at the walls, 0 = off");
  f("solver", "viscous_wall_band", s.solver.viscous_wall_band, opt,
    "viscous multigrid: walls of that band: 0 none, 1 drum disc, 2 box sides, 3 both");
  f("solver", "viscous_coarse_direct", s.solver.viscous_coarse_direct, opt,
    "viscous multigrid: the coarsest level solved exactly (false: symmetric sweeps, the hierarchy as deep as the blocks allow)");
  f("solver", "viscous_coarse_direct_max", s.solver.viscous_coarse_direct_max, opt,
    "viscous multigrid: the exact solve sits at the first coarse level of at most this many unknowns (global)");
  f("output", "snapshot_interval", s.output.snapshot_interval, opt, "simulated seconds between snapshots");
  f("output", "checkpoint_interval", s.output.checkpoint_interval, opt,
    "simulated seconds between checkpoints");
  f("output", "pictures", s.output.pictures, opt, "write PNG pictures");
  f("output", "picture_interval", s.output.picture_interval, opt, "simulated seconds between pictures");
  f("init", "motion", s.init.motion, opt, "initial velocity: rest or solid-body");
}

struct KeyInfo {
  std::string section;  // "" for the top-level keys name, description
  std::string key;
  KeyType type;
  Need need;
  std::string help;
  std::string path() const { return section.empty() ? key : section + "." + key; }
};

// Every key a scene may hold, [species2] included, in canonical order.
const std::vector<KeyInfo>& scene_keys();
// The key of that path ("drum.fill"), or null.
const KeyInfo* find_scene_key(const std::string& path);
// The valid key or section name closest to an unknown one ("" if none is close).
std::string nearest_scene_name(const std::string& unknown, bool sections);
const char* key_type_name(KeyType t);

}  // namespace drum
