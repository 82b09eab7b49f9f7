// Halo exchange, sums and agglomeration of one multigrid level (level_comm.hpp).
#include "core/pressure/level_comm.hpp"

#include <stdexcept>

#include "core/par_for.hpp"

namespace drum::pressure {

namespace {

// Linear index of (i, j, k) inside box r, x fastest.
KOKKOS_INLINE_FUNCTION long box_index(const Range3& r, int i, int j, int k) {
  return (i - r.lo[0]) + long(r.extent(0)) * ((j - r.lo[1]) + long(r.extent(1)) * (k - r.lo[2]));
}

void pack(const Range3& r, const ScalarField& f, const View1<Real>& buf, long base) {
  par_for("pressure::pack", r, KOKKOS_LAMBDA(int i, int j, int k) { buf(base + box_index(r, i, j, k)) = f(i, j, k); });
}
void unpack(const Range3& r, const ScalarField& f, const View1<Real>& buf, long base) {
  par_for("pressure::unpack", r, KOKKOS_LAMBDA(int i, int j, int k) { f(i, j, k) = buf(base + box_index(r, i, j, k)); });
}

void ensure(View1<Real>& v, long n) {
  if (long(v.extent(0)) < n) v = View1<Real>("pressure::halo_buffer", n);
}

}  // namespace

LevelComm::LevelComm(MPI_Comm comm, const int nb[3][2]) : comm_(comm) {
  for (int a = 0; a < 3; ++a)
    for (int s = 0; s < 2; ++s) nb_[a][s] = nb[a][s];
  if (comm_ != MPI_COMM_NULL) {
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
  }
}

LevelComm::LevelComm(const Decomposition& d) : decomp_(&d), comm_(d.comm()), rank_(d.rank()), size_(d.size()) {
  for (int a = 0; a < 3; ++a)
    for (int s = 0; s < 2; ++s) nb_[a][s] = d.neighbour(a, s);
}

void LevelComm::exchange(const Grid& g, const ScalarField& f) const {
  if (!member()) return;
  if (decomp_) {
    decomp_->exchange(f, g, -1);
    return;
  }
  for (int a = 0; a < g.dim; ++a) {
    if (nb_[a][0] == MPI_PROC_NULL && nb_[a][1] == MPI_PROC_NULL) continue;
    Range3 slab = g.all_cells();
    const long n = slab.size() / slab.extent(a);
    ensure(send_, 2 * n);
    ensure(recv_, 2 * n);
    for (int s = 0; s < 2; ++s) {  // send the layer next to side s, receive the ghost of side 1-s
      Range3 src = slab, dst = slab;
      src.lo[a] = s == 0 ? g.ng[a] : g.ng[a] + g.n[a] - 1;
      dst.lo[a] = s == 0 ? g.ng[a] + g.n[a] : g.ng[a] - 1;
      src.hi[a] = src.lo[a] + 1;
      dst.hi[a] = dst.lo[a] + 1;
      if (nb_[a][s] != MPI_PROC_NULL) pack(src, f, send_, s * n);
      Kokkos::fence();
      auto sh = Kokkos::create_mirror_view(send_);
      auto rh = Kokkos::create_mirror_view(recv_);
      Kokkos::deep_copy(sh, send_);
      MPI_Sendrecv(sh.data() + s * n, int(n), MPI_DOUBLE, nb_[a][s], 40 + 2 * a + s, rh.data() + s * n, int(n),
                   MPI_DOUBLE, nb_[a][1 - s], 40 + 2 * a + s, comm_, MPI_STATUS_IGNORE);
      Kokkos::deep_copy(recv_, rh);
      if (nb_[a][1 - s] != MPI_PROC_NULL) unpack(dst, f, recv_, s * n);
    }
  }
}

Real LevelComm::sum(Real v) const {
  Real out = v;
  if (size_ > 1) MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_SUM, comm_);
  return out;
}
void LevelComm::sum(Real* v, int n) const {
  if (size_ > 1) MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_SUM, comm_);
}
Real LevelComm::max(Real v) const {
  Real out = v;
  if (size_ > 1) MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_MAX, comm_);
  return out;
}
void LevelComm::max(Real* v, int n) const {
  if (size_ > 1) MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_MAX, comm_);
}
void LevelComm::sum_exact(std::int64_t* v, int n) const {
  if (size_ > 1) MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_INT64_T, MPI_SUM, comm_);
}
int LevelComm::min(int v) const {
  int out = v;
  if (size_ > 1) MPI_Allreduce(&v, &out, 1, MPI_INT, MPI_MIN, comm_);
  return out;
}

Agglomeration::Agglomeration(const LevelComm& comm, const Grid& local, const Grid& root)
    : comm_(comm), local_(local), root_(root) {
  int mine[6] = {local.offset[0], local.offset[1], local.offset[2], local.n[0], local.n[1], local.n[2]};
  std::vector<int> all(6 * comm.size());
  MPI_Gather(mine, 6, MPI_INT, all.data(), 6, MPI_INT, 0, comm.comm());
  if (comm.rank() == 0)
    for (int r = 0; r < comm.size(); ++r) {
      offsets_.push_back({{all[6 * r], all[6 * r + 1], all[6 * r + 2]}});
      sizes_.push_back({{all[6 * r + 3], all[6 * r + 4], all[6 * r + 5]}});
    }
}

Range3 Agglomeration::local_range(int centring) const {
  return centring < 0 ? local_.cells() : local_.faces(centring);
}

Range3 Agglomeration::root_range(int r, int centring) const {
  Range3 b;
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = root_.ng[a] + offsets_[r][a];
    b.hi[a] = b.lo[a] + sizes_[r][a] + (a == centring ? 1 : 0);
  }
  return b;
}

void Agglomeration::gather(const ScalarField& local_field, const ScalarField& root_field, int centring) const {
  const Range3 lr = local_range(centring);
  View1<Real> buf("pressure::gather_send", lr.size());
  pack(lr, local_field, buf, 0);
  Kokkos::fence();
  auto buf_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), buf);
  const int p = comm_.size();
  std::vector<int> counts(p, 0), displs(p, 0);
  long total = 0;
  if (comm_.rank() == 0)
    for (int r = 0; r < p; ++r) {
      counts[r] = int(root_range(r, centring).size());
      displs[r] = int(total);
      total += counts[r];
    }
  View1<Real> all("pressure::gather_recv", comm_.rank() == 0 ? total : 0);
  auto all_h = Kokkos::create_mirror_view(all);
  MPI_Gatherv(buf_h.data(), int(lr.size()), MPI_DOUBLE, all_h.data(), counts.data(), displs.data(), MPI_DOUBLE, 0,
              comm_.comm());
  if (comm_.rank() != 0) return;
  Kokkos::deep_copy(all, all_h);
  for (int r = 0; r < p; ++r) unpack(root_range(r, centring), root_field, all, displs[r]);
}

void Agglomeration::scatter(const ScalarField& root_field, const ScalarField& local_field) const {
  const Range3 lr = local_.cells();
  const int p = comm_.size();
  std::vector<int> counts(p, 0), displs(p, 0);
  long total = 0;
  View1<Real> all;
  if (comm_.rank() == 0) {
    for (int r = 0; r < p; ++r) {
      counts[r] = int(root_range(r, -1).size());
      displs[r] = int(total);
      total += counts[r];
    }
    all = View1<Real>("pressure::scatter_send", total);
    for (int r = 0; r < p; ++r) pack(root_range(r, -1), root_field, all, displs[r]);
    Kokkos::fence();
  }
  auto all_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), all);
  View1<Real> buf("pressure::scatter_recv", lr.size());
  auto buf_h = Kokkos::create_mirror_view(buf);
  MPI_Scatterv(all_h.data(), counts.data(), displs.data(), MPI_DOUBLE, buf_h.data(), int(lr.size()), MPI_DOUBLE, 0,
               comm_.comm());
  Kokkos::deep_copy(buf, buf_h);
  unpack(lr, local_field, buf, 0);
}

}  // namespace drum::pressure
