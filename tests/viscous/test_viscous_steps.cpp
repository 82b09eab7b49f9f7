// Hidden measuring harness ([.viscous-steps], not in ctest): runs the time
// stepper on a scene and prints the distribution of viscous V-cycles per step
// (mean, median, p90, max and where the maxima are), the viscous seconds and
// the seconds per cycle. The ViscousOptions come from the environment, so one
// build compares the candidates of docs/viscous.md on real steps:
//   V_SCENE=santos V_DIM=2 V_N=64 V_STEPS=300 V_GAMMA=2 build/tests/drum_tests "[.viscous-steps]"
// It checks only that every solve converged. The test at the end asserts the
// bound of issue 5 on the real start-up steps of the santos section.
// A reproducer of the hard steps: V_CHECKPOINT=DIR/checkpoint.h5 starts from
// a drum_kokkos checkpoint of the same scene (e.g. santos 2D 256 at t = 0.22
// s, `--set output.checkpoint_interval=0.22`), V_T_END stops at that time,
// V_SAVE=FILE writes a checkpoint at the end or once t >= V_SAVE_AT (the
// next reproducer's start),
// V_VERBOSE=2 prints every step's count (1 also counts the viscous pieces).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/io/checkpoint.hpp"
#include "core/scene/scene.hpp"
#include "core/stepper/stepper.hpp"

using namespace drum;

namespace {
int ienv(const char* n, int d) { const char* v = std::getenv(n); return v ? std::atoi(v) : d; }
Real renv(const char* n, Real d) { const char* v = std::getenv(n); return v ? std::atof(v) : d; }
std::string senv(const char* n, const char* d) { const char* v = std::getenv(n); return v ? v : d; }

viscous::ViscousOptions env_options() {
  viscous::ViscousOptions o;
  o.pre_sweeps = ienv("V_PRE", o.pre_sweeps);
  o.post_sweeps = ienv("V_POST", o.post_sweeps);
  o.coarse_sweeps = ienv("V_CS", o.coarse_sweeps);
  o.coarse_direct = ienv("V_DIRECT", o.coarse_direct);
  o.coarse_direct_max = ienv("V_DIRECT_MAX", int(o.coarse_direct_max));
  o.min_coarse = ienv("V_MINC", o.min_coarse);
  o.restart = ienv("V_RESTART", o.restart);
  o.gamma = ienv("V_GAMMA", o.gamma);
  o.gamma_levels = ienv("V_GAMMA_LEVELS", o.gamma_levels);
  o.coarse_pre_sweeps = ienv("V_CPRE", o.coarse_pre_sweeps);
  o.coarse_post_sweeps = ienv("V_CPOST", o.coarse_post_sweeps);
  o.eta_coarsening = ienv("V_ETAC", o.eta_coarsening);
  o.edge_mean = ienv("V_EDGE", o.edge_mean);
  o.stiff_sweeps = ienv("V_STIFF", o.stiff_sweeps);
  o.stiff_ratio = renv("V_STIFF_RATIO", o.stiff_ratio);
  o.stiff_levels = ienv("V_STIFF_LEVELS", o.stiff_levels);
  o.assembled = ienv("V_ASSEMBLED", o.assembled);
  o.guess = ienv("V_GUESS", o.guess);
  o.scaled_guess = ienv("V_SCALED", o.scaled_guess);
  o.wall_layers = renv("V_WALL_LAYERS", o.wall_layers);
  o.wall_band = ienv("V_WALL_BAND", o.wall_band);
  o.flexible = ienv("V_FLEXIBLE", o.flexible);
  o.trace = ienv("V_TRACE", o.trace);
  o.corner_sweeps = ienv("V_CORNER", o.corner_sweeps);
  o.odd_coarsening = ienv("V_ODD", o.odd_coarsening);
  o.side_transfer = ienv("V_SIDE", o.side_transfer);
  o.plane_shear = ienv("V_PLANE", o.plane_shear);
  return o;
}
// Connected pieces (face neighbours, 2D/3D) of the cells with eta > eta_min:
// islands of viscous material in the air each bring rigid-body modes.
int viscous_pieces(const Grid& g, const ScalarField& eta, Real eta_min, int& largest_rest) {
  auto e = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), eta);
  const Range3 r = g.cells();
  const int nx = r.hi[0] - r.lo[0], ny = r.hi[1] - r.lo[1], nz = r.hi[2] - r.lo[2];
  std::vector<int> lab(size_t(nx) * ny * nz, -1);
  auto id = [&](int i, int j, int k) { return (size_t(k) * ny + j) * nx + i; };
  int pieces = 0;
  std::vector<int> sizes;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (lab[id(i, j, k)] >= 0 || !(e(i + r.lo[0], j + r.lo[1], k + r.lo[2]) > eta_min)) continue;
        std::vector<Int3> stack = {Int3{{i, j, k}}};
        lab[id(i, j, k)] = pieces;
        int size = 0;
        while (!stack.empty()) {
          const Int3 c = stack.back();
          stack.pop_back();
          ++size;
          for (int a = 0; a < g.dim; ++a)
            for (int s = -1; s <= 1; s += 2) {
              Int3 q = c;
              q[a] += s;
              if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= nx || q[1] >= ny || q[2] >= nz) continue;
              if (lab[id(q[0], q[1], q[2])] >= 0 || !(e(q[0] + r.lo[0], q[1] + r.lo[1], q[2] + r.lo[2]) > eta_min))
                continue;
              lab[id(q[0], q[1], q[2])] = pieces;
              stack.push_back(q);
            }
        }
        sizes.push_back(size);
        ++pieces;
      }
  std::sort(sizes.begin(), sizes.end());
  largest_rest = sizes.size() > 1 ? sizes[sizes.size() - 2] : 0;
  return pieces;
}
// The scene text a drum_kokkos checkpoint records (core/app/run_command.cpp:
// everything but when the run ends and what it writes).
std::string checkpoint_scene_text(const Scene& scene) {
  Scene s = scene;
  s.time.end = 0;
  s.time.revs = 0;
  s.output = Scene::Output{};
  return s.canonical_toml();
}
}  // namespace

TEST_CASE("viscous steps: cycle distribution of a scene", "[.viscous-steps]") {
  const std::string scene_name = senv("V_SCENE", "santos");
  const int steps = ienv("V_STEPS", 300);
  std::vector<SceneOverride> o = {{"grid.dim", senv("V_DIM", "2")}, {"grid.cells", senv("V_N", "64")},
                                  {"time.end", "1000"}};
  if (scene_name == "santos") o.push_back({"drum.omega", "1.45"});
  if (const char* e = std::getenv("V_SET")) o.push_back(parse_set_argument(e));
  const Scene scene = load_scene(scene_name, o, scene_search_dirs(DRUM_SCENE_DIR));
  DrumSetup s = make_drum_setup(scene, MPI_COMM_WORLD);
  const std::string start = senv("V_CHECKPOINT", ""), save = senv("V_SAVE", "");
  if (!start.empty()) {
    io::read_checkpoint(start, *s.dec, s.state, checkpoint_scene_text(scene));
    s.dec->exchange(s.state.alpha);
    if (s.state.bidisperse()) s.dec->exchange(s.state.c);
    s.dec->exchange(s.state.p);
    s.dec->exchange(s.state.u);
  }
  const Real t_end = renv("V_T_END", 1e30), t_save = renv("V_SAVE_AT", 1e30);
  bool saved = false;
  const long step0 = s.state.step;
  StepperOptions so = stepper_options(scene);
  so.viscous = env_options();
  so.viscous_max_cycles = ienv("V_MAXC", so.viscous_max_cycles);
  Stepper st(s, so, mixture_params(scene), scene.drum.omega);
  const int verbose = ienv("V_VERBOSE", 0);
  std::vector<int> it;
  double secs = 0;
  int failed = 0;
  for (int n = 0; n < steps && s.state.t < t_end; ++n) {
    const StepStats ss = st.step();
    it.push_back(ss.viscous_iterations);
    secs += ss.seconds.viscous;
    failed += ss.viscous_residual > so.viscous_tol ? 1 : 0;
    if (!save.empty() && !saved && s.state.t >= t_save) {
      io::write_checkpoint(save, *s.dec, s.state, checkpoint_scene_text(scene));
      saved = true;
    }
    if (verbose == 2 && s.dec->rank() == 0)
      std::printf("step %ld t %.4f dt %.3e cycles %d res %.2e viscous %.3f s\n", long(s.state.step), double(s.state.t),
                  double(ss.dt), ss.viscous_iterations, double(ss.viscous_residual), ss.seconds.viscous);
    if (verbose == 1 && s.dec->size() == 1) {
      int rest = 0;
      const int pieces = viscous_pieces(s.local(), st.viscosity(), renv("V_ETA_MIN", 1), rest);
      std::printf("step %d t %.4f dt %.3e cycles %d res %.2e pieces %d second %d\n", n + 1, s.state.t, ss.dt,
                  ss.viscous_iterations, ss.viscous_residual, pieces, rest);
    }
  }
  std::vector<int> q = it;
  std::sort(q.begin(), q.end());
  const int n = int(it.size());
  long sum = 0;
  for (int v : it) sum += v;
  const int mx = q.back();
  std::string where;
  int over = 0;
  for (int k = 0; k < n; ++k) {
    if (it[k] > 15) ++over;
    if (it[k] >= mx - 2 && where.size() < 120) where += " " + std::to_string(step0 + k + 1) + ":" + std::to_string(it[k]);
  }
  if (!save.empty() && !saved) io::write_checkpoint(save, *s.dec, s.state, checkpoint_scene_text(scene));
  if (s.dec->rank() == 0)
    std::printf("viscous steps %s dim=%s N=%s steps=%d t=%.3f: mean %.2f median %d p90 %d max %d over15 %d "
                "failed %d | viscous %.2f s, %.2e s/cycle | maxima at%s\n",
                scene_name.c_str(), senv("V_DIM", "2").c_str(), senv("V_N", "64").c_str(), n, s.state.t,
                double(sum) / n, q[n / 2], q[(9 * n) / 10], mx, over, failed, secs, secs / double(sum),
                where.c_str());
  REQUIRE(failed == 0);
}

// The start-up of the santos section (steps 60-130: the bed yields, the
// flowing layer forms; before the local relaxation up to 27 cycles at N = 64
// and 36 at N = 128): every step's solve within 15 cycles, at two resolutions.
TEST_CASE("viscous steps: santos start-up in <= 15 cycles per step, 2D N = 32, 64", "[viscous][verification]") {
  for (const char* N : {"32", "64"}) {
    const std::vector<SceneOverride> o = {{"grid.dim", "2"}, {"grid.cells", N}, {"drum.omega", "1.45"},
                                          {"time.end", "1000"}};
    const Scene scene = load_scene("santos", o, scene_search_dirs(DRUM_SCENE_DIR));
    DrumSetup s = make_drum_setup(scene, MPI_COMM_WORLD);
    Stepper st(s, scene);
    int mx = 0, at = 0;
    for (int n = 0; n < 130; ++n) {
      const StepStats ss = st.step();
      REQUIRE(ss.viscous_residual <= scene.solver.viscous_tol);
      if (ss.viscous_iterations > mx) { mx = ss.viscous_iterations; at = n + 1; }
    }
    if (s.dec->rank() == 0) std::printf("viscous steps santos N=%s: max %d cycles at step %d\n", N, mx, at);
    REQUIRE(mx <= 15);
  }
}
