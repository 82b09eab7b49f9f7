// Halo exchange of Decomposition (core/decomposition.hpp).
//
// Along axis a, with n owned cells, g = ng ghost layers and s = 1 for a face
// field of family a (0 otherwise), storage indices along a are
//   lower ghosts [0, g), owned [g, g + n + s), upper ghosts [n + g + s, n + 2g + s).
// The lower ghosts hold global positions offset - g .. offset - 1, which the
// lower neighbour (n' cells, offset' = offset - n') stores at [n', n' + g);
// the upper ghosts hold offset + n + s .. offset + n + s + g - 1, stored by
// the upper neighbour at [g + s, 2g + s). So every block sends [n, n + g)
// up and [g + s, 2g + s) down; for faces this skips the shared block face,
// which both sides own. A periodic axis with one block wraps onto itself
// with the same index arithmetic (global N is global 0).
#include <climits>
#include <stdexcept>
#include <string>

#include "core/decomposition.hpp"
#include "core/halo_pack.hpp"

namespace drum {

namespace {

void check_field(const ScalarField& field, const Grid& block, int centring) {
  if (centring < -1 || centring >= block.dim)
    throw std::invalid_argument("Decomposition::exchange: centring must be -1 (cells) or a face family in [0, " +
                                std::to_string(block.dim) + "), got " + std::to_string(centring));
  for (int a = 0; a < 3; ++a) {
    const int want = block.extent(a) + (centring == a ? 1 : 0);
    if (int(field.extent(a)) != want)
      throw std::invalid_argument("Decomposition::exchange: field '" + field.label() + "' has extent " +
                                  std::to_string(field.extent(a)) + " along axis " + std::to_string(a) + ", the block grid needs " +
                                  std::to_string(want) + " (centring " + std::to_string(centring) + ")");
  }
}

// Largest slab any exchange of this block can need (any centring, any axis).
long max_slab(const Grid& block) {
  long m = 0;
  for (int a = 0; a < 3; ++a) {
    long s = block.ng[a];
    for (int b = 0; b < 3; ++b)
      if (b != a) s *= block.extent(b) + 1;
    m = s > m ? s : m;
  }
  return m;
}

template <class V, class H>
void copy_prefix(const H& dst, const V& src, long count) {
  if ((const void*)dst.data() == (const void*)src.data()) return;  // host backend: mirror is the buffer itself
  const auto r = Kokkos::pair<long, long>(0, count);
  Kokkos::deep_copy(Kokkos::subview(dst, r), Kokkos::subview(src, r));
}

}  // namespace

void Decomposition::reserve_buffers(long count) const {
  if (long(buf_[0].extent(0)) >= count) return;
  for (int i = 0; i < 4; ++i) {
    buf_[i] = View1<Real>(Kokkos::ViewAllocateWithoutInitializing("halo::buffer"), count);
    buf_h_[i] = Kokkos::create_mirror_view(buf_[i]);
  }
}

void Decomposition::exchange(ScalarField field, int centring) const { exchange(field, local_, centring); }

void Decomposition::exchange(FaceField& u) const {
  for (int f = 0; f < 3; ++f)
    if (u[f].size() > 0) exchange(u[f], local_, f);
}

void Decomposition::exchange(ScalarField field, const Grid& block, int centring) const {
  check_field(field, block, centring);
  for (int a = 0; a < 3; ++a) {
    if (block.ng[a] == 0) continue;
    if (neighbour_[a][0] == MPI_PROC_NULL && neighbour_[a][1] == MPI_PROC_NULL) continue;
    if (block.n[a] < block.ng[a])
      throw std::invalid_argument("Decomposition::exchange: block of " + std::to_string(block.n[a]) + " cells along axis " +
                                  std::to_string(a) + " is thinner than its " + std::to_string(block.ng[a]) + " ghost layers");
    reserve_buffers(max_slab(block));
    exchange_axis(field, block, centring, a);
  }
}

void Decomposition::exchange_axis(const ScalarField& field, const Grid& block, int centring, int a) const {
  const int s = centring == a ? 1 : 0, n = block.n[a], g = block.ng[a];
  Range3 base;
  for (int b = 0; b < 3; ++b) {
    if (b < a) { base.lo[b] = 0; base.hi[b] = int(field.extent(b)); }  // ghosts of axes done: corners
    else { base.lo[b] = block.ng[b]; base.hi[b] = block.ng[b] + block.n[b] + (centring == b ? 1 : 0); }
  }
  Range3 send_lo = base, send_hi = base, recv_lo = base, recv_hi = base;
  send_lo.lo[a] = g + s;     send_lo.hi[a] = 2 * g + s;
  send_hi.lo[a] = n;         send_hi.hi[a] = n + g;
  recv_lo.lo[a] = 0;         recv_lo.hi[a] = g;
  recv_hi.lo[a] = n + g + s; recv_hi.hi[a] = n + 2 * g + s;
  const long count = send_lo.size();
  if (count > INT_MAX) throw std::length_error("Decomposition::exchange: halo slab too large for one MPI message");
  const int lo = neighbour_[a][0], hi = neighbour_[a][1];

  if (lo == rank_) {  // periodic with one block along a: wrap onto ourselves
    halo::pack_box(field, send_lo, buf_[0]);
    halo::pack_box(field, send_hi, buf_[1]);
    halo::unpack_box(field, recv_lo, buf_[1]);
    halo::unpack_box(field, recv_hi, buf_[0]);
    return;
  }
  if (lo != MPI_PROC_NULL) halo::pack_box(field, send_lo, buf_[0]);
  if (hi != MPI_PROC_NULL) halo::pack_box(field, send_hi, buf_[1]);
  Kokkos::fence();
  for (int i = 0; i < 2; ++i) copy_prefix(buf_h_[i], buf_[i], count);
  // Tags tell the two messages apart when both neighbours are one rank
  // (two blocks on a periodic axis).
  const int tag_up = 100 + 2 * a, tag_down = 101 + 2 * a, c = int(count);
  MPI_Request req[4];
  MPI_Irecv(buf_h_[2].data(), c, MPI_DOUBLE, lo, tag_up, comm_, &req[0]);
  MPI_Irecv(buf_h_[3].data(), c, MPI_DOUBLE, hi, tag_down, comm_, &req[1]);
  MPI_Isend(buf_h_[0].data(), c, MPI_DOUBLE, lo, tag_down, comm_, &req[2]);
  MPI_Isend(buf_h_[1].data(), c, MPI_DOUBLE, hi, tag_up, comm_, &req[3]);
  MPI_Waitall(4, req, MPI_STATUSES_IGNORE);
  for (int i = 2; i < 4; ++i) copy_prefix(buf_[i], buf_h_[i], count);
  if (lo != MPI_PROC_NULL) halo::unpack_box(field, recv_lo, buf_[2]);
  if (hi != MPI_PROC_NULL) halo::unpack_box(field, recv_hi, buf_[3]);
}

}  // namespace drum
