// Global numbering, gathers and factor of the exact coarsest-level solve
// (coarse_direct.hpp). The numbering is built once per geometry on the host
// (a few hundred faces); factor() and solve() run their loops as kernels.
#include "core/viscous/coarse_direct.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace drum::viscous {

namespace {

struct Numbering {
  long nx, ny;
  int dim;
  Int3 n_global;
  std::vector<long> keys;  // sorted: the unknowns in global order

  long key(int f, const long* gp) const { return ((gp[2] * (ny + 1) + gp[1]) * (nx + 1) + gp[0]) * dim + f; }
  void decode(long key, int& f, long* gp) const {
    f = int(key % dim);
    long rest = key / dim;
    gp[0] = rest % (nx + 1);
    rest /= nx + 1;
    gp[1] = rest % (ny + 1);
    gp[2] = rest / (ny + 1);
  }
  // The unknown of face (f, gp) in global indices, -1 if outside or not an unknown.
  int id(int f, const long* gp) const {
    for (int b = 0; b < 3; ++b) {
      const long hi = b < dim ? n_global[b] - 1 + (b == f ? 1 : 0) : 0;
      if (gp[b] < 0 || gp[b] > hi) return -1;
    }
    const long k = key(f, gp);
    const auto it = std::lower_bound(keys.begin(), keys.end(), k);
    return it != keys.end() && *it == k ? int(it - keys.begin()) : -1;
  }
};

// The faces of slot s of the row of face (f, gp) (viscous_stencil.hpp's order).
void slot_face(int dim, int f, const long* gp, int s, int& a, long* q) {
  for (int b = 0; b < 3; ++b) q[b] = gp[b];
  a = f;
  if (s == 0) return;
  if (s <= 2 * dim) {
    const int ax = (s - 1) / 2;
    q[ax] += (s - 1) % 2 == 0 ? -1 : 1;
    return;
  }
  const int m = (s - 2 * dim - 1) / 4, t = (s - 2 * dim - 1) % 4;
  a = m < f ? m : m + 1;  // the m-th family other than f
  if (t == 1 || t == 3) q[f] -= 1;
  if (t == 2 || t == 3) q[a] += 1;
}

}  // namespace

CoarseDirect::CoarseDirect(const Decomposition& dec, const Grid& g, const ViscousCoef& c)
    : dec_(dec), dim_(g.dim), ns_(stencil_slots(g.dim)) {
  Numbering num{g.n_global[0], g.n_global[1], g.dim, g.n_global, {}};
  std::vector<long> mine, mine_keys;
  for (int f = 0; f < dim_; ++f) {
    const auto act = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.act[f]);
    Range3 r = g.cells();  // gather_global's owned faces: the upper outer face on the upper block only
    if (g.offset[f] + g.n[f] == g.n_global[f]) r.hi[f] += 1;
    for (int k = r.lo[2]; k < r.hi[2]; ++k)
      for (int j = r.lo[1]; j < r.hi[1]; ++j)
        for (int i = r.lo[0]; i < r.hi[0]; ++i) {
          if (!act(i, j, k)) continue;
          const long gp[3] = {g.global_index(0, i), g.global_index(1, j), g.dim == 3 ? g.global_index(2, k) : 0};
          mine.push_back(pack_fface(f, i, j, k));
          mine_keys.push_back(num.key(f, gp));
        }
  }
  n_mine_ = int(mine.size());
  const int size = dec.size();
  counts_.assign(size, 0);
  displs_.assign(size, 0);
  MPI_Allgather(&n_mine_, 1, MPI_INT, counts_.data(), 1, MPI_INT, dec.comm());
  long total = 0;
  for (int r = 0; r < size; ++r) {
    displs_[r] = int(total);
    total += counts_[r];
  }
  std::vector<long> all_keys(total);
  MPI_Allgatherv(mine_keys.data(), n_mine_, MPI_LONG, all_keys.data(), counts_.data(), displs_.data(), MPI_LONG,
                 dec.comm());
  num.keys = all_keys;
  std::sort(num.keys.begin(), num.keys.end());
  if (std::adjacent_find(num.keys.begin(), num.keys.end()) != num.keys.end())
    throw std::logic_error("viscous::CoarseDirect: a face owned by two blocks");

  // Rows and columns of every position of the concatenation, and the band.
  auto row_h = Kokkos::View<int*, Kokkos::HostSpace>("row_of", total);
  auto col_h = Kokkos::View<int*, Kokkos::HostSpace>("cols", total * ns_);
  long kl = 0, ku = 0;
  for (long p = 0; p < total; ++p) {
    int f;
    long gp[3], q[3];
    num.decode(all_keys[p], f, gp);
    const int r = num.id(f, gp);
    row_h(p) = r;
    for (int s = 0; s < ns_; ++s) {
      int a;
      slot_face(dim_, f, gp, s, a, q);
      const int col = num.id(a, q);
      col_h(p * ns_ + s) = col;
      if (col >= 0) {
        kl = std::max(kl, long(r) - col);
        ku = std::max(ku, long(col) - r);
      }
    }
  }
  lu_ = allocate_band(total, int(kl), int(ku));
  row_of_ = View1<int>("viscous::direct_row", total);
  cols_ = View1<int>("viscous::direct_cols", total * ns_);
  Kokkos::deep_copy(row_of_, row_h);
  Kokkos::deep_copy(cols_, col_h);
  mine_ = View1<long>("viscous::direct_mine", n_mine_);
  Kokkos::deep_copy(mine_, Kokkos::View<long*, Kokkos::HostSpace, Kokkos::MemoryUnmanaged>(mine.data(), mine.size()));

  // The stored faces (ghosts included) that are unknowns, and their ids.
  std::vector<long> store;
  std::vector<int> store_id;
  for (int f = 0; f < dim_; ++f) {
    const Range3 r = g.all_faces(f);
    for (int k = r.lo[2]; k < r.hi[2]; ++k)
      for (int j = r.lo[1]; j < r.hi[1]; ++j)
        for (int i = r.lo[0]; i < r.hi[0]; ++i) {
          const long gp[3] = {g.global_index(0, i), g.global_index(1, j), g.dim == 3 ? g.global_index(2, k) : 0};
          const int id = num.id(f, gp);
          if (id < 0) continue;
          store.push_back(pack_fface(f, i, j, k));
          store_id.push_back(id);
        }
  }
  n_store_ = int(store.size());
  store_ = View1<long>("viscous::direct_store", n_store_);
  store_id_ = View1<int>("viscous::direct_store_id", n_store_);
  Kokkos::deep_copy(store_, Kokkos::View<long*, Kokkos::HostSpace, Kokkos::MemoryUnmanaged>(store.data(), store.size()));
  Kokkos::deep_copy(store_id_,
                    Kokkos::View<int*, Kokkos::HostSpace, Kokkos::MemoryUnmanaged>(store_id.data(), store_id.size()));

  row_counts_.resize(size);
  row_displs_.resize(size);
  for (int r = 0; r < size; ++r) {
    row_counts_[r] = counts_[r] * ns_;
    row_displs_[r] = displs_[r] * ns_;
  }
  rows_mine_ = View1<Real>("viscous::direct_rows", long(n_mine_) * ns_);
  vec_mine_ = View1<Real>("viscous::direct_vec", n_mine_);
  // One rank: the concatenation is this rank's part (no copy, no MPI).
  rows_all_ = size == 1 ? rows_mine_ : View1<Real>("viscous::direct_rows_all", total * ns_);
  vec_all_ = size == 1 ? vec_mine_ : View1<Real>("viscous::direct_vec_all", total);
  work_ = View1<Real>("viscous::direct_work", total);
}

void CoarseDirect::allgather(const View1<Real>& mine, const View1<Real>& all, const std::vector<int>& counts,
                             const std::vector<int>& displs) const {
  if (dec_.size() == 1) return;
  const auto mh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mine);  // fences
  const auto ah = Kokkos::create_mirror_view(Kokkos::HostSpace(), all);
  MPI_Allgatherv(mh.data(), int(mh.extent(0)), MPI_DOUBLE, ah.data(), counts.data(), displs.data(), MPI_DOUBLE,
                 dec_.comm());
  Kokkos::deep_copy(all, ah);
}

void CoarseDirect::factor(const ViscousStencil& st) {
  pack_rows(dim_, st, mine_, n_mine_, rows_mine_);
  allgather(rows_mine_, rows_all_, row_counts_, row_displs_);
  fill_band(rows_all_, row_of_, cols_, lu_.n, ns_, lu_);
  factor_band(lu_);
  int info = 0;
  Kokkos::deep_copy(info, Kokkos::subview(lu_.info, 0));
  if (info != 0)
    throw std::runtime_error("viscous::CoarseDirect: zero pivot in column " + std::to_string(info - 1) + " of " +
                             std::to_string(lu_.n));
}

void CoarseDirect::solve(const FaceField& b, const FaceField& x) {
  pack_faces(b, mine_, n_mine_, vec_mine_);
  allgather(vec_mine_, vec_all_, counts_, displs_);
  solve_band(lu_, vec_all_, row_of_, work_);
  unpack_faces(work_, store_, store_id_, n_store_, x);
}

}  // namespace drum::viscous
