// The scene: every physical and numerical parameter of one run, in SI units,
// with the sections and keys of INTERFACE.md ("Scene files (TOML) and their
// keys"); DESIGN.md section 1 gives the meaning of the material constants
// (JFP mu(I) rheology: mu_s, mu_2, i0; rho_gp = phi rho_p; eta_max cap).
//
// A Scene is built only by the loader (scene_loader.cpp), which validates
// every value (scene_validate.cpp); a Scene that exists is therefore
// consistent, and kernels may rely on it (mu_2 > mu_s, 0 < fill < 1, ...).
// The keys themselves are listed once, in visit_scene_keys (scene_keys.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/scene/input_error.hpp"
#include "core/types.hpp"

namespace drum {

// The second species of a bi-disperse bed (CASES.md, species 1 starts on x < 0).
struct Species {
  Real rho_p = 0;  // particle density [kg/m^3]
  Real d_p = 0;    // particle diameter [m]
  Real mu_s = 0;   // static friction coefficient
  Real mu_2 = 0;   // limiting friction coefficient at large I
};

struct Scene {
  std::string name;
  std::string description;

  struct Drum {
    Real radius = 0;  // [m]
    Real length = 0;  // full drum length W [m]; 3D simulates z in [0, W/2]; 0 = not given (2D)
    Real omega = 0;   // [rad/s], positive = counter-clockwise seen from +z
    Real fill = 0;    // bed area fraction of the cross-section at rest
  } drum;

  struct Material {
    Real rho_p = 0, d_p = 0, mu_s = 0, mu_2 = 0;
    Real i0 = 0.279;
    Real phi = 0.6;        // solid fraction of the flowing granular phase
    Real eta_max = 1550;   // viscosity cap [Pa s]
  } material;

  struct Rheology {
    // "jfp" (DESIGN.md section 1) or "barker-gray": the partially regularised
    // mu(I) of Barker & Gray (2017) below the well-posed range's lower edge
    // (kernels/rheology/barker_gray_point.hpp).
    std::string law = "jfp";
  } rheology;

  struct Air {
    Real rho = 1.2;     // [kg/m^3]
    Real eta = 1.8e-5;  // [Pa s]
  } air;

  std::optional<Species> species2;  // present only in bi-disperse scenes

  struct GridP {
    int dim = 2;
    int cells = 0;  // cells across the drum diameter
  } grid;

  struct Time {
    // Exactly one of end / revs is given in the scene; when revs is given,
    // end = revs 2 pi / |omega| and revs stays > 0 (revs == 0: end was given).
    Real end = 0;   // [s]
    Real revs = 0;  // drum revolutions
    Real co = 0.8;
    Real co_alpha = 0;   // Courant over faces beside alpha >= co_alpha (0: all faces)
    Real dt_max = 0.01;  // [s]
  } time;

  struct Solver {
    Real poisson_tol = 1e-8;  // relative residual
    Real viscous_tol = 1e-8;  // relative residual
    bool vof_open_polygon = true;  // drum: PLIC in the open part of a cut cell (docs/vof.md)
    int picard = 0;           // extra Picard passes on the lagged viscosity
    std::string emptied_pressure = "air";  // p^n of cells the VoF emptied: keep, reset, air, scale or blend (docs/stepper.md)
    Real emptied_blend_alpha = 0.1;        // blend: a cell ending above this alpha keeps p^n (a_e, docs/stepper.md)
    // The solvers' own defaults (test_scene_solver_keys checks they agree
    // with StepperOptions and viscous::ViscousOptions); docs/viscous.md.
    int poisson_max_iterations = 200;
    int viscous_max_cycles = 100;
    int viscous_sweeps = 4;        // pre- and post-smoothing sweeps of the viscous V-cycle
    int viscous_block_sweeps = 1;  // corner (2D) / edge (3D) block passes at stiff faces
    int viscous_stiff_sweeps = 4;  // extra sweeps on the stiff faces
    int viscous_restart = 30;      // GMRES restart length
    // The half drum's box sides in the viscous multigrid (docs/viscous.md "Session 8").
    bool viscous_odd_coarsening = true;  // odd counts at a no-slip box end coarsen to ceil(n/2)
    bool viscous_side_transfer = true;   // transfers extrapolate across box sides
    bool viscous_plane_shear = true;     // zero cross term of the shear on a box side's plane
    // Session 9 (docs/viscous.md): the least-squares multiple of the caller's
    // deviation as the guess, and the band of local relaxation at the walls.
    bool viscous_scaled_guess = true;  // start from c (u - Omega x r), c of the smallest residual
    Real viscous_wall_layers = 5;      // band width [h] at the walls of viscous_wall_band, 0 = off
    int viscous_wall_band = 2;         // walls of the band: 0 none, 1 drum disc, 2 box sides, 3 both
    // Session 12: the coarsest level solved exactly (banded LU of the whole
    // level), at the first level of at most that many unknowns.
    bool viscous_coarse_direct = true;
    int viscous_coarse_direct_max = 200;
  } solver;

  struct Output {
    Real snapshot_interval = 0.5;     // simulated seconds between HDF5 snapshots
    Real checkpoint_interval = 10.0;  // simulated seconds between checkpoints
    bool pictures = true;             // write section_*.png and angle.png
    Real picture_interval = 0.5;      // simulated seconds between section pictures
  } output;

  struct Init {
    std::string motion = "rest";  // "rest" or "solid-body" (rotating with the drum: impulsive start)
  } init;

  // Every key with its value, in a fixed order and with round-trip
  // precision: load(canonical_toml()) gives the same Scene, and two scenes
  // are the same exactly when their canonical texts are (restart check).
  std::string canonical_toml() const;
  // Fr = Omega^2 R / g (Mellmann's regime map, CASES.md).
  Real froude(Real g = 9.81) const;
  bool bidisperse() const { return species2.has_value(); }
  // Simulated z extent: W/2 in 3D (symmetry plane at z = 0), 0 in 2D.
  Real half_length() const { return grid.dim == 3 ? 0.5 * drum.length : 0; }
};

// One `--set SECTION.KEY=VALUE` (or a short option such as --omega, which
// is its alias). The value stays text until the key's type is known.
struct SceneOverride {
  std::string key;    // "drum.omega"
  std::string value;  // "1.45"
};

// Splits "SECTION.KEY=VALUE"; InputError when there is no '=' or no key.
SceneOverride parse_set_argument(const std::string& arg);

// Where built-in scenes are looked up, first match wins: $DRUM_SCENE_DIR,
// <executable dir>/scenes, <executable dir>/../share/drum_kokkos/scenes,
// then compiled_dir (the DRUM_SCENE_DIR of the build, may be null).
std::vector<std::string> scene_search_dirs(const char* compiled_dir);

// Loads a built-in scene by NAME or a FILE.toml (a name ending in .toml or
// containing '/'), applies the overrides in order on the TOML table, then
// checks keys and types and validates every value. Throws InputError.
Scene load_scene(const std::string& name_or_file, const std::vector<SceneOverride>& overrides,
                 const std::vector<std::string>& search_dirs);

// The same from TOML text; origin names the text in error messages and
// default_name is the scene name when the text has no `name` key.
Scene load_scene_text(const std::string& toml_text, const std::string& origin,
                      const std::string& default_name,
                      const std::vector<SceneOverride>& overrides = {});

// The built-in scenes (every *.toml of the first search dir that has any),
// sorted by name, each loaded and validated.
std::vector<Scene> builtin_scenes(const std::vector<std::string>& search_dirs);
std::vector<std::string> builtin_scene_names(const std::vector<std::string>& search_dirs);

// Throws InputError naming the first value that is out of range or
// inconsistent. Called by the loader; exposed for tests and the stepper.
void validate_scene(const Scene& s);

}  // namespace drum
