// One function per drum_kokkos subcommand, called by the thin main after the
// command line has been parsed and validated (core/cli/options.hpp). Each
// runs on all ranks of comm and returns the process exit status (0 ok,
// 2 bad input, 3 a run that became unstable: INTERFACE.md). They may throw
// InputError for input only they can check; the main reports it as status 2.
#pragma once

#include <mpi.h>

#include "core/cli/options.hpp"

namespace drum {

int run_command(const RunOptions& o, MPI_Comm comm);       // core/app/run_command.cpp
int sweep_command(const RunOptions& o, MPI_Comm comm);     // core/app/commands.cpp
int converge_command(const RunOptions& o, MPI_Comm comm);  // core/app/commands.cpp
int scenes_command(const RunOptions& o, MPI_Comm comm);    // core/app/commands.cpp

// Dispatches on o.command.
int run_app(const RunOptions& o, MPI_Comm comm);

}  // namespace drum
