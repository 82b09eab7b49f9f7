// `drum_kokkos converge poisson-mms`: the cut-cell variable-coefficient
// Poisson operator against a manufactured solution on the disc with a
// zero-flux wall (core/pressure/poisson_mms.hpp), solved by MG-CG to 1e-10.
// Errors: sum kappa |e| h^2, sqrt(sum kappa e^2 h^2), max |e| over open cells
// (cut cells included); wall time includes geometry, setup and solve.
#include "core/converge/converge.hpp"
#include "core/pressure/poisson_mms.hpp"

namespace drum {

ConvergeCase make_poisson_mms_case() {
  ConvergeCase c;
  c.name = "poisson-mms";
  c.description = "cut-cell variable-coefficient Poisson, manufactured solution on the disc, zero-flux wall";
  c.default_cells = {32, 64, 128, 256, 512};
  c.run = [](int n, MPI_Comm comm) {
    pressure::MgOptions opt;
    opt.tol = 1e-10;  // far below the discretisation error at every rung
    const pressure::MmsResult r = pressure::run_poisson_mms(2, n, comm, true, opt);
    ConvergeRow row;
    row.n = n;
    row.cells = r.open_cells;
    row.wall_s = r.wall_s;
    row.error_l1 = r.error_l1;
    row.error_l2 = r.error_l2;
    row.error_max = r.error_max;
    return row;
  };
  return c;
}

}  // namespace drum
