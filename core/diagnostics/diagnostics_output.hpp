// The drum figures in the run's outputs (INTERFACE.md): summary.json keys,
// timeseries.csv columns and profiles.csv. Serial: call on rank 0 (every
// rank holds the same figures).
#pragma once

#include <string>
#include <vector>

#include "core/diagnostics/angle_tracker.hpp"
#include "core/diagnostics/drum_diagnostics.hpp"
#include "core/diagnostics/regime.hpp"

namespace drum {

// Regime inputs from the latest figures and the tracker's oscillation.
RegimeVerdict classify_run(const DrumFigures& latest, const AngleTracker& tracker, Real froude,
                           const RegimeThresholds& th = {});

// Sets regime, regime_evidence, angle_deg (mean over the tracker's window,
// the latest angle if it holds none), angle_std_deg, s_shape,
// flowing_layer_depth (+ _lab, _rel), surface_velocity_max, airborne_fraction,
// wall_coverage, kinetic_energy, steady, theta_start_deg / theta_stop_deg /
// period (null unless an oscillation was detected), and in 3D
// angle_endwall_deg and endwall_velocity_ratio. NaN is written as null.
void add_figures(io::Json& summary, const DrumFigures& latest, const AngleTracker& tracker,
                 const RegimeVerdict& verdict, int dim);

// timeseries.csv columns contributed by the diagnostics (the run adds t, dt,
// kinetic_energy, granular_mass, mass_drift ...), and one row of their values.
std::vector<std::string> timeseries_columns(int dim);
std::vector<double> timeseries_values(const DrumFigures& f, int dim);

// profiles.csv: header profile,coord,x,y,z,u_total,u_minus_rigid,alpha; one
// row per valid sample; profile is depth (coord = depth below the surface
// along the mid-chord normal), surface (coord = chord coordinate from the
// midpoint, positive towards +x, one cell below the fitted line) or axial
// (3D, coord = z). u_total and u_minus_rigid are downhill components.
void write_profiles_csv(const std::string& path, const DrumFigures& f);

}  // namespace drum
