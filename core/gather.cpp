// MPI_Gatherv / MPI_Scatterv of packed interior blocks (core/gather.hpp).
#include "core/gather.hpp"

#include <climits>
#include <stdexcept>
#include <string>

#include "core/halo_pack.hpp"

namespace drum {

namespace {

void check_args(const Decomposition& d, const ScalarField& f, int centring, int root, const char* who) {
  const Grid& g = d.local_grid();
  if (centring < -1 || centring >= g.dim)
    throw std::invalid_argument(std::string(who) + ": centring must be -1 or a face family in [0, " + std::to_string(g.dim) + "), got " +
                                std::to_string(centring));
  if (root < 0 || root >= d.size())
    throw std::invalid_argument(std::string(who) + ": root " + std::to_string(root) + " not in [0, " + std::to_string(d.size()) + ")");
  for (int a = 0; a < 3; ++a)
    if (int(f.extent(a)) != g.extent(a) + (centring == a ? 1 : 0))
      throw std::invalid_argument(std::string(who) + ": field '" + f.label() + "' does not match the local grid along axis " + std::to_string(a));
}

// The part of block g (a rank's grid) a gather takes (with_last: the upper
// face along f even when not the upper outer block, as scatter does), in
// storage indices of that block.
Range3 owned_box(const Grid& g, int centring, bool with_last) {
  Range3 r = g.cells();
  if (centring >= 0 && (with_last || g.offset[centring] + g.n[centring] == g.n_global[centring])) r.hi[centring] += 1;
  return r;
}

int checked_int(long v, const char* who) {
  if (v > INT_MAX) throw std::length_error(std::string(who) + ": array too large for one MPI message");
  return int(v);
}

// Visits every value of block g's box in buffer order with its position in
// the global array.
template <class F>
void for_each_global(const Grid& g, const Range3& box, int centring, F&& f) {
  const long ex = g.n_global[0] + (centring == 0 ? 1 : 0), ey = g.n_global[1] + (centring == 1 ? 1 : 0);
  long pos = 0;
  for (int k = box.lo[2]; k < box.hi[2]; ++k)
    for (int j = box.lo[1]; j < box.hi[1]; ++j)
      for (int i = box.lo[0]; i < box.hi[0]; ++i, ++pos)
        f(pos, g.global_index(0, i) + ex * (g.global_index(1, j) + ey * long(g.global_index(2, k))));
}

// Counts and displacements of every rank's part, computed on every rank
// (block_grid needs no communication), so that a size problem throws on all
// ranks alike instead of leaving some of them inside the collective.
long part_layout(const Decomposition& d, int centring, bool with_last, std::vector<int>& counts, std::vector<int>& displs, const char* who) {
  counts.resize(d.size());
  displs.resize(d.size());
  long total = 0;
  for (int r = 0; r < d.size(); ++r) {
    counts[r] = checked_int(owned_box(d.block_grid(r), centring, with_last).size(), who);
    displs[r] = checked_int(total, who);
    total += counts[r];
  }
  checked_int(total, who);
  return total;
}

}  // namespace

long global_array_size(const Grid& global, int centring) {
  long s = 1;
  for (int a = 0; a < 3; ++a) s *= global.n_global[a] + (centring == a ? 1 : 0);
  return s;
}

std::vector<Real> gather_global(const Decomposition& d, ScalarField f, int centring, int root) {
  check_args(d, f, centring, root, "gather_global");
  const Range3 mine = owned_box(d.local_grid(), centring, false);
  const int count = checked_int(mine.size(), "gather_global");
  View1<Real> buf(Kokkos::ViewAllocateWithoutInitializing("gather::buffer"), count);
  halo::pack_box(f, mine, buf);
  auto buf_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), buf);

  const bool is_root = d.rank() == root;
  std::vector<int> counts, displs;
  const long total = part_layout(d, centring, false, counts, displs, "gather_global");
  if (total != global_array_size(d.global_grid(), centring)) throw std::logic_error("gather_global: blocks do not tile the global array");
  std::vector<Real> packed(is_root ? total : 0);
  MPI_Gatherv(buf_h.data(), count, MPI_DOUBLE, packed.data(), counts.data(), displs.data(), MPI_DOUBLE, root, d.comm());
  if (!is_root) return {};
  std::vector<Real> out(packed.size());
  for (int r = 0; r < d.size(); ++r) {
    const Grid g = d.block_grid(r);
    const Real* src = packed.data() + displs[r];
    for_each_global(g, owned_box(g, centring, false), centring, [&](long pos, long gpos) { out[gpos] = src[pos]; });
  }
  return out;
}

void scatter_global(const Decomposition& d, const std::vector<Real>& global, ScalarField f, int centring, int root) {
  check_args(d, f, centring, root, "scatter_global");
  const bool is_root = d.rank() == root;
  std::vector<int> counts, displs;
  std::vector<Real> packed;
  // Root's size check decides for all ranks, so nobody is left in Scatterv.
  long n_root = is_root ? long(global.size()) : 0;
  MPI_Bcast(&n_root, 1, MPI_LONG, root, d.comm());
  if (n_root != global_array_size(d.global_grid(), centring))
    throw std::invalid_argument("scatter_global: global array has " + std::to_string(n_root) + " values, the grid needs " +
                                std::to_string(global_array_size(d.global_grid(), centring)));
  const long total = part_layout(d, centring, true, counts, displs, "scatter_global");
  if (is_root) {
    packed.resize(total);
    for (int r = 0; r < d.size(); ++r) {
      const Grid g = d.block_grid(r);
      Real* dst = packed.data() + displs[r];
      for_each_global(g, owned_box(g, centring, true), centring, [&](long pos, long gpos) { dst[pos] = global[gpos]; });
    }
  }
  const Range3 mine = owned_box(d.local_grid(), centring, true);
  const int count = checked_int(mine.size(), "scatter_global");
  View1<Real> buf(Kokkos::ViewAllocateWithoutInitializing("scatter::buffer"), count);
  auto buf_h = Kokkos::create_mirror_view(buf);
  MPI_Scatterv(packed.data(), counts.data(), displs.data(), MPI_DOUBLE, buf_h.data(), count, MPI_DOUBLE, root, d.comm());
  Kokkos::deep_copy(buf, buf_h);
  halo::unpack_box(f, mine, buf);
  Kokkos::fence();
}

}  // namespace drum
