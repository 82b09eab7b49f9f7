// Decomposition: Cartesian communicator, block sizes and offsets, global
// reductions (the halo exchange lives in core/halo_exchange.cpp).
#include "core/decomposition.hpp"

#include <climits>
#include <stdexcept>
#include <string>

namespace drum {

namespace {

const char* axis_name(int a) { return a == 0 ? "x" : (a == 1 ? "y" : "z"); }

// Chooses the process grid: explicit entries are kept, zeros are filled by
// MPI_Dims_create; in 2D the z axis is never split. Throws on every rank
// alike (the inputs are the same everywhere), before any communicator exists.
Int3 choose_dims(int size, int dim, Int3 dims) {
  for (int a = 0; a < 3; ++a)
    if (dims[a] < 0) throw std::invalid_argument("Decomposition: dims must be >= 0 (0 = choose), got " + std::to_string(dims[a]) + " along " + axis_name(a));
  if (dim == 2) {
    if (dims[2] > 1) throw std::invalid_argument("Decomposition: a 2D grid cannot be split along z (dims z = " + std::to_string(dims[2]) + ")");
    dims[2] = 1;
  }
  long fixed = 1;
  for (int a = 0; a < 3; ++a)
    if (dims[a] > 0) fixed *= dims[a];
  if (size % fixed != 0 || (dims[0] > 0 && dims[1] > 0 && dims[2] > 0 && fixed != size))
    throw std::invalid_argument("Decomposition: dims " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
                                std::to_string(dims[2]) + " do not fit " + std::to_string(size) + " ranks");
  int d[3] = {dims[0], dims[1], dims[2]};
  MPI_Dims_create(size, 3, d);
  return {{d[0], d[1], d[2]}};
}

void check_blocks(const Grid& global, Int3 dims, Int3 periodic) {
  for (int a = 0; a < 3; ++a) {
    const int n_min = global.n_global[a] / dims[a];  // the smallest block
    const bool exchanged = dims[a] > 1 || periodic[a];
    if (exchanged && n_min < global.ng[a])
      throw std::invalid_argument(std::string("Decomposition: ") + std::to_string(global.n_global[a]) + " cells along " + axis_name(a) +
                                  " over " + std::to_string(dims[a]) + " blocks give blocks of " + std::to_string(n_min) +
                                  " cells, fewer than the " + std::to_string(global.ng[a]) + " ghost layers (use fewer ranks along " +
                                  axis_name(a) + " or more cells)");
  }
}

Grid normalised_global(const Grid& g) {
  if (g.dim != 2 && g.dim != 3) throw std::invalid_argument("Decomposition: dim must be 2 or 3, got " + std::to_string(g.dim));
  for (int a = 0; a < 3; ++a) {
    if (g.n_global[a] < 1) throw std::invalid_argument(std::string("Decomposition: global cells along ") + axis_name(a) + " must be >= 1");
    if (g.ng[a] < 0) throw std::invalid_argument(std::string("Decomposition: ghost layers along ") + axis_name(a) + " must be >= 0");
  }
  if (g.dim == 2 && (g.n_global[2] != 1 || g.ng[2] != 0))
    throw std::invalid_argument("Decomposition: a 2D grid has n_global z = 1 and no z ghosts");
  Grid r = g;
  r.n = r.n_global;
  r.offset = {{0, 0, 0}};
  return r;
}

}  // namespace

int Decomposition::block_cells(int n_global, int parts, int coord) {
  return n_global / parts + (coord < n_global % parts ? 1 : 0);
}

int Decomposition::block_offset(int n_global, int parts, int coord) {
  const int rem = n_global % parts;
  return coord * (n_global / parts) + (coord < rem ? coord : rem);
}

Decomposition::Decomposition(MPI_Comm parent, const Grid& global, Int3 periodic, Int3 dims) : global_(normalised_global(global)) {
  for (int a = 0; a < 3; ++a) periodic_[a] = periodic[a] ? 1 : 0;
  if (global_.dim == 2) periodic_[2] = 0;  // no z direction in 2D
  MPI_Comm_size(parent, &size_);
  dims_ = choose_dims(size_, global_.dim, dims);
  check_blocks(global_, dims_, periodic_);
  // reorder = 0: rank r of parent is rank r here, so results are predictable.
  // MPI_Cart_create returns a new communicator: our messages never mix with
  // those of the parent or of other decompositions.
  int d[3] = {dims_[0], dims_[1], dims_[2]}, per[3] = {periodic_[0], periodic_[1], periodic_[2]};
  MPI_Cart_create(parent, 3, d, per, 0, &comm_);
  MPI_Comm_rank(comm_, &rank_);
  int c[3];
  MPI_Cart_coords(comm_, rank_, 3, c);
  for (int a = 0; a < 3; ++a) {
    coords_[a] = c[a];
    MPI_Cart_shift(comm_, a, 1, &neighbour_[a][0], &neighbour_[a][1]);
  }
  local_ = block_grid(rank_);
}

Decomposition::~Decomposition() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized && comm_ != MPI_COMM_NULL) MPI_Comm_free(&comm_);
}

Grid Decomposition::block_grid(int rank) const {
  if (rank < 0 || rank >= size_) throw std::out_of_range("Decomposition::block_grid: rank " + std::to_string(rank) + " not in [0, " + std::to_string(size_) + ")");
  int c[3];
  MPI_Cart_coords(comm_, rank, 3, c);
  Grid g = global_;
  for (int a = 0; a < 3; ++a) {
    g.n[a] = block_cells(global_.n_global[a], dims_[a], c[a]);
    g.offset[a] = block_offset(global_.n_global[a], dims_[a], c[a]);
  }
  return g;
}

bool Decomposition::on_outer_boundary(int a, int s) const { return s == 0 ? coords_[a] == 0 : coords_[a] == dims_[a] - 1; }

Real Decomposition::sum(Real v) const {
  Real r = 0;
  MPI_Allreduce(&v, &r, 1, MPI_DOUBLE, MPI_SUM, comm_);
  return r;
}
Real Decomposition::max(Real v) const {
  Real r = 0;
  MPI_Allreduce(&v, &r, 1, MPI_DOUBLE, MPI_MAX, comm_);
  return r;
}
Real Decomposition::min(Real v) const {
  Real r = 0;
  MPI_Allreduce(&v, &r, 1, MPI_DOUBLE, MPI_MIN, comm_);
  return r;
}
long Decomposition::sum(long v) const {
  long r = 0;
  MPI_Allreduce(&v, &r, 1, MPI_LONG, MPI_SUM, comm_);
  return r;
}
long Decomposition::max(long v) const {
  long r = 0;
  MPI_Allreduce(&v, &r, 1, MPI_LONG, MPI_MAX, comm_);
  return r;
}
long Decomposition::min(long v) const {
  long r = 0;
  MPI_Allreduce(&v, &r, 1, MPI_LONG, MPI_MIN, comm_);
  return r;
}
void Decomposition::sum(Real* v, int count) const {
  if (count > 0) MPI_Allreduce(MPI_IN_PLACE, v, count, MPI_DOUBLE, MPI_SUM, comm_);
}
void Decomposition::sum(long* v, int count) const {
  if (count > 0) MPI_Allreduce(MPI_IN_PLACE, v, count, MPI_LONG, MPI_SUM, comm_);
}

void Decomposition::max(Real* v, int count) const {
  if (count > 0) MPI_Allreduce(MPI_IN_PLACE, v, count, MPI_DOUBLE, MPI_MAX, comm_);
}
void Decomposition::sum_exact(std::int64_t* v, int count) const {
  if (count > 0) MPI_Allreduce(MPI_IN_PLACE, v, count, MPI_INT64_T, MPI_SUM, comm_);
}

static_assert(sizeof(Real) == sizeof(double), "reductions send Real as MPI_DOUBLE");

}  // namespace drum
