// `drum_kokkos run`: one scene, from its validated RunOptions to the output
// folder. Until the time stepper lands (issue 5) this builds the drum and
// writes the initial state's outputs: summary.json (regime "initial"),
// timeseries.csv (its t = 0 row), section PNGs, an HDF5/XDMF snapshot and a
// checkpoint, and says on stderr that time stepping is not yet available.
#include <cstdio>

#include "core/app/run_app.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/checkpoint.hpp"
#include "core/io/csv_writer.hpp"
#include "core/io/hdf5_snapshot.hpp"
#include "core/run/drum_setup.hpp"
#include "core/run/run_summary.hpp"
#include "core/run/section_pictures.hpp"

namespace drum {

namespace {

// Replaces the flat bed by the checkpoint's state; a checkpoint of another
// scene, grid or a damaged file is bad input (status 2, one line).
void restart_from(const std::string& dir, const Scene& scene, DrumSetup& s) {
  try {
    io::read_checkpoint(dir + "/checkpoint.h5", *s.dec, s.state, scene.canonical_toml());
  } catch (const io::IoError& e) {
    throw InputError(std::string("--restart ") + dir + ": " + e.what());
  }
  s.dec->exchange(s.state.alpha);
  if (s.state.bidisperse()) s.dec->exchange(s.state.c);
  s.dec->exchange(s.state.p);
  s.dec->exchange(s.state.u);
}

}  // namespace

int run_command(const RunOptions& o, MPI_Comm comm) {
  const double t0 = MPI_Wtime();
  const Scene& scene = o.scene;
  DrumSetup s = make_drum_setup(scene, comm);
  const bool root = s.dec->rank() == 0;
  if (!o.restart_dir.empty()) restart_from(o.restart_dir, scene, s);
  if (root) io::ensure_directory(o.out_dir);
  MPI_Barrier(comm);
  const StateFigures fig = state_figures(s);

  // Written only after the restart (if any) succeeded: bad input writes nothing.
  std::vector<io::NamedField> fields = {{"alpha", s.state.alpha}, {"p", s.state.p}, {"kappa", s.geom.kappa}};
  if (s.state.bidisperse()) fields.push_back({"c", s.state.c});
  io::SnapshotWriter snapshots(o.out_dir, *s.dec);
  snapshots.write(s.state.t, fields, &s.state.u);
  io::write_checkpoint(o.out_dir + "/checkpoint.h5", *s.dec, s.state, scene.canonical_toml());
  if (scene.output.pictures) write_section_pictures(s, o.out_dir, "00000", scene.name + ": initial state, t = 0 s");

  if (root) {
    io::TimeSeriesWriter ts(o.out_dir + "/timeseries.csv", {"t", "dt", "granular_mass", "mass_drift", "alpha_min", "alpha_max"});
    ts.add_row({0.0, 0.0, fig.granular_volume * scene.material.phi * scene.material.rho_p, 0.0, fig.alpha_min,
                fig.alpha_max});
    ts.flush();
    RunTally tally;
    tally.regime = "initial";
    tally.status = "initial state only: time stepping is not yet available";
    tally.wall_time = MPI_Wtime() - t0;
    io::write_json(o.out_dir + "/summary.json", make_run_summary(scene, s, tally, fig, fig));
    std::fprintf(stderr,
                 "drum_kokkos: built %s (%dD, %d x %d x %d cells, %ld open, fill %.10f)%s; wrote the state to %s\n"
                 "drum_kokkos: time stepping is not yet available\n",
                 scene.name.c_str(), s.global.dim, s.global.n_global[0], s.global.n_global[1], s.global.n_global[2],
                 s.geom.open_cells, fig.fill, o.restart_dir.empty() ? "" : ", restored from its checkpoint", o.out_dir.c_str());
  }
  return 0;
}

}  // namespace drum
