// Parallel checkpoint write and verified read (see checkpoint.hpp).
#include "core/io/checkpoint.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/io/atomic_file.hpp"
#include "core/io/file_seal.hpp"
#include "core/io/hdf5_util.hpp"
#include "core/io/pack_block.hpp"

namespace drum::io {
namespace {

const char* const kFormat = "drum_kokkos checkpoint";
const double kFormatVersion = 2;  // 2: sealed (core/io/file_seal.hpp)

struct Item {
  std::string name;
  ScalarField field;
  int family;  // -1: cell centred, else face family
};

std::vector<Item> items_of(const State& s, int dim) {
  std::vector<Item> v{{"alpha", s.alpha, -1}};
  if (s.bidisperse()) v.push_back({"c", s.c, -1});
  v.push_back({"p", s.p, -1});
  const char* names[3] = {"u_x", "u_y", "u_z"};
  for (int f = 0; f < dim; ++f) v.push_back({names[f], s.u[f], f});
  return v;
}

// The part of one item a rank transfers: storage box, global start/extent.
// Writing, the upper boundary face of a block belongs to the block above
// (so `owned` ends before it unless the block is the last one); reading,
// every rank takes all faces bounding its cells.
struct Part {
  Range3 box;
  Int3 start, extent, owned;
};

Part part_of(const Grid& g, int family, bool for_write) {
  Part p;
  p.box = g.cells();
  p.start = g.offset;
  p.extent = g.n_global;
  p.owned = g.n;
  if (family >= 0) {
    const bool last = g.offset[family] + g.n[family] == g.n_global[family];
    p.extent[family] += 1;
    p.owned[family] += last ? 1 : 0;
    p.box.hi[family] += for_write ? (last ? 1 : 0) : 1;
  }
  return p;
}

std::uint64_t mix(std::uint64_t x) {  // splitmix64 finaliser
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// Order-independent sum over the owned elements of hash(global index, bits):
// the same value whatever the decomposition.
std::uint64_t local_checksum(const double* data, const Part& p) {
  const long n0 = p.box.extent(0), n1 = p.box.extent(1);
  std::uint64_t sum = 0;
  for (int k = 0; k < p.owned[2]; ++k)
    for (int j = 0; j < p.owned[1]; ++j)
      for (int i = 0; i < p.owned[0]; ++i) {
        std::uint64_t bits;
        std::memcpy(&bits, &data[i + n0 * (j + n1 * k)], sizeof bits);
        const std::uint64_t gidx =
            std::uint64_t(p.start[0] + i) + std::uint64_t(p.extent[0]) * (std::uint64_t(p.start[1] + j) + std::uint64_t(p.extent[1]) * std::uint64_t(p.start[2] + k));
        sum += mix(bits ^ mix(gidx));
      }
  return sum;
}

std::uint64_t global_checksum(const double* data, const Part& p, MPI_Comm comm) {
  std::uint64_t s = local_checksum(data, p);
  MPI_Allreduce(MPI_IN_PLACE, &s, 1, MPI_UINT64_T, MPI_SUM, comm);
  return s;
}

Int3 counts(const Range3& r) { return {{r.extent(0), r.extent(1), r.extent(2)}}; }

std::string dims_text(const std::vector<long long>& v) {
  std::string s;
  for (size_t a = 0; a < v.size(); ++a) s += (a ? "x" : "") + std::to_string(v[a]);
  return s;
}

bool write_metadata(hid_t file, const Metadata& meta, MPI_Comm comm) {
  h5::Id gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
  H5Pset_attr_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);  // keep the caller's order
  h5::Id group(H5Gcreate2(file, "metadata", H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), H5Gclose);
  bool ok = group.valid();
  long n = long(meta.size());
  MPI_Bcast(&n, 1, MPI_LONG, 0, comm);
  for (long m = 0; m < n; ++m) {
    const std::string key = h5::broadcast(size_t(m) < meta.size() ? meta[m].first : "", comm);
    const std::string value = h5::broadcast(size_t(m) < meta.size() ? meta[m].second : "", comm);
    ok = h5::write_attr(group.get(), key, value) && ok;
  }
  return ok;
}

herr_t collect_name(hid_t, const char* name, const H5A_info_t*, void* names) {
  static_cast<std::vector<std::string>*>(names)->push_back(name);
  return 0;
}

Metadata read_metadata(hid_t file) {
  Metadata meta;
  if (H5Lexists(file, "metadata", H5P_DEFAULT) <= 0) return meta;
  h5::Id group(H5Gopen2(file, "metadata", H5P_DEFAULT), H5Gclose);
  std::vector<std::string> names;
  hsize_t idx = 0;
  if (H5Aiterate2(group.get(), H5_INDEX_CRT_ORDER, H5_ITER_INC, &idx, collect_name, &names) < 0) {
    names.clear();
    idx = 0;
    H5Aiterate2(group.get(), H5_INDEX_NAME, H5_ITER_INC, &idx, collect_name, &names);
  }
  for (const auto& k : names) {
    std::string v;
    if (h5::read_attr(group.get(), k, v)) meta.emplace_back(k, v);
  }
  return meta;
}

// A generous upper bound of the file's size: data, scene text, user block
// and HDF5's metadata (a few KiB per dataset).
unsigned long long checkpoint_bytes(const Grid& g, const State& s, const std::string& scene_text) {
  unsigned long long bytes = kSealBytes + scene_text.size() + 16384;
  for (const Item& it : items_of(s, g.dim)) {
    Int3 n = g.n_global;
    if (it.family >= 0) n[it.family] += 1;
    bytes += 8ull * (unsigned long long)(n[0]) * (unsigned long long)(n[1]) * (unsigned long long)(n[2]) + 4096;
  }
  return bytes;
}

}  // namespace

void write_checkpoint(const std::string& path, MPI_Comm comm, const Grid& g, const State& s,
                      const std::string& scene_text, const Metadata& metadata) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  long pid0 = long(::getpid());
  MPI_Bcast(&pid0, 1, MPI_LONG, 0, comm);
  const std::string tmp = temp_name(path, pid0);
  h5::Status st;
  if (rank == 0) {
    const std::string problem = folder_problem(dir_name(path));
    st.check(problem.empty(), "cannot write checkpoint " + path + ": " + problem);
    const unsigned long long bytes = checkpoint_bytes(g, s, scene_text);
    const std::string full = problem.empty() ? space_problem(dir_name(path), bytes) : "";
    st.check(full.empty(), "cannot write checkpoint " + path + ": " + full + " (it needs about " +
                               std::to_string(bytes / 1024) + " KiB)");
  }
  st.raise(comm);
  {
    h5::Quiet quiet;
    h5::Id file = h5::create_file(tmp, comm, kSealBytes);
    st.check(file.valid(), "cannot create checkpoint " + tmp);
    const hid_t f = file.get();
    for (const Item& it : items_of(s, g.dim)) {
      const Part p = part_of(g, it.family, true);
      View1<Real> buf("io::checkpoint_buf", size_t(p.box.size()));
      pack_box(it.field, p.box, buf);
      const auto buf_h = Kokkos::create_mirror_view_and_copy(HostSpace(), buf);
      const h5::Box box = h5::make_box(p.extent, p.start, counts(p.box));
      st.check(h5::write_doubles(f, it.name, box, buf_h.data()), "cannot write /" + it.name + " of " + path);
      st.check(h5::write_attr(f, "checksum_" + it.name, global_checksum(buf_h.data(), p, comm)),
               "cannot write checksum of " + path);
    }
    const Int3 n = g.n_global;
    bool ok = h5::write_attr(f, "format", std::string(kFormat)) && h5::write_attr(f, "format_version", kFormatVersion);
    ok = h5::write_attr(f, "time", double(s.t)) && h5::write_attr(f, "step", std::vector<long long>{s.step}) && ok;
    ok = h5::write_attr(f, "dim", std::vector<long long>{g.dim}) && ok;
    ok = h5::write_attr(f, "n_global", std::vector<long long>{n[0], n[1], n[2]}) && ok;
    ok = h5::write_attr(f, "h", double(g.h)) && h5::write_attr(f, "ranks", std::vector<long long>{size}) && ok;
    ok = h5::write_attr(f, "origin_x", double(g.origin[0])) && h5::write_attr(f, "origin_y", double(g.origin[1])) &&
         h5::write_attr(f, "origin_z", double(g.origin[2])) && ok;
    st.check(ok, "cannot write attributes of " + path);
    st.check(h5::write_text(f, "scene_toml", scene_text, comm), "cannot write scene of " + path);
    st.check(write_metadata(f, metadata, comm), "cannot write metadata of " + path);
    st.check(file.reset(), "cannot close checkpoint " + tmp + " (disk full?)");
  }
  MPI_Barrier(comm);
  try {
    st.raise(comm);
    seal_file(tmp, kFormat, comm);
  } catch (const IoError&) {
    if (rank == 0) ::unlink(tmp.c_str());
    throw;
  }
  h5::Status done;
  if (rank == 0) {
    try {
      commit_temp_file(tmp, path);
    } catch (const IoError& e) {
      done.check(false, e.what());
    }
  }
  done.raise(comm);
}

namespace {

// First line where two texts differ, for the mismatch message.
std::string first_difference(const std::string& a, const std::string& b) {
  size_t pa = 0, pb = 0;
  for (int line = 1;; ++line) {
    const size_t ea = a.find('\n', pa), eb = b.find('\n', pb);
    const std::string la = pa <= a.size() ? a.substr(pa, ea - pa) : "";
    const std::string lb = pb <= b.size() ? b.substr(pb, eb - pb) : "";
    if (la != lb || (ea == std::string::npos) != (eb == std::string::npos))
      return "line " + std::to_string(line) + " is '" + la + "' in the checkpoint, '" + lb + "' in this run";
    if (ea == std::string::npos) return "texts differ";
    pa = ea + 1;
    pb = eb + 1;
  }
}

// Format, grid and scene checks; the same outcome on every rank.
void check_header(hid_t f, const std::string& path, const Grid& g, const State& s, const std::string& scene,
                  h5::Status& st) {
  std::string format;
  std::vector<long long> n, dim;
  if (!st.check(h5::read_attr(f, "format", format) && format == kFormat,
                "cannot read checkpoint " + path + ": not a drum_kokkos checkpoint"))
    return;
  if (!st.check(h5::read_attr(f, "n_global", n) && h5::read_attr(f, "dim", dim) && n.size() == 3 && dim.size() == 1,
                "cannot read checkpoint " + path + ": grid attributes missing (corrupt file?)"))
    return;
  const std::vector<long long> want{g.n_global[0], g.n_global[1], g.n_global[2]};
  if (!st.check(n == want && dim[0] == g.dim, "checkpoint " + path + " holds a " + std::to_string(dim[0]) + "D " +
                                                  dims_text(n) + " grid, this run has a " + std::to_string(g.dim) +
                                                  "D " + dims_text(want) + " grid"))
    return;
  std::string text;
  if (!st.check(h5::read_text(f, "scene_toml", text), "cannot read the scene of checkpoint " + path)) return;
  if (!st.check(text == scene, "checkpoint " + path + " was written for another scene: " + first_difference(text, scene)))
    return;
  const bool has_c = H5Lexists(f, "c", H5P_DEFAULT) > 0;
  st.check(has_c == s.bidisperse(), "checkpoint " + path + (has_c ? " has" : " has no") +
                                        " species concentration c, this run " + (has_c ? "has none" : "needs it"));
}


// Collective: the checkpoint opened for reading after its seal is checked
// (libhdf5 and MPI-IO never parse a damaged file); IoError on every rank
// for an unreadable, damaged or non-HDF5 file.
h5::Id open_checkpoint(const std::string& path, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  h5::Status st;
  if (rank == 0) {
    const bool readable = ::access(path.c_str(), R_OK) == 0;
    const int err = errno;
    st.check(readable, "cannot read checkpoint " + path + ": " + std::strerror(err));
  }
  st.raise(comm);
  const std::string damaged = check_seal(path, kFormat, comm);
  st.check(damaged.empty(), "cannot read checkpoint " + path + ": " + damaged);
  st.raise(comm);
  h5::Quiet quiet;
  h5::Id file = h5::open_file(path, comm);
  st.check(file.valid(), "cannot read checkpoint " + path + ": not an HDF5 file, or truncated or corrupt");
  st.raise(comm);
  return file;
}

}  // namespace

std::string metadata_value(const Metadata& m, const std::string& key) {
  for (const auto& kv : m)
    if (kv.first == key) return kv.second;
  return "";
}

Metadata read_checkpoint_metadata(const std::string& path, MPI_Comm comm) {
  const h5::Id file = open_checkpoint(path, comm);
  h5::Quiet quiet;
  return read_metadata(file.get());
}

CheckpointInfo read_checkpoint(const std::string& path, MPI_Comm comm, const Grid& g, State& s,
                               const std::string& expected_scene_text) {
  const h5::Id file = open_checkpoint(path, comm);
  const std::string scene = h5::broadcast(expected_scene_text, comm);
  h5::Status st;
  h5::Quiet quiet;
  const hid_t f = file.get();
  check_header(f, path, g, s, scene, st);
  st.raise(comm);
  // Everything is read and verified before the State is touched, so a bad
  // file leaves the caller's fields as they were.
  using HostBuf = Kokkos::View<Real*, Layout, HostSpace>;
  const std::vector<Item> items = items_of(s, g.dim);
  std::vector<HostBuf> bufs;
  for (const Item& it : items) {
    const Part p = part_of(g, it.family, false);
    HostBuf buf_h("io::checkpoint_buf_h", size_t(p.box.size()));
    std::string err;
    const h5::Box box = h5::make_box(p.extent, p.start, counts(p.box));
    st.check(h5::read_doubles(f, it.name, box, buf_h.data(), &err), "cannot read checkpoint " + path + ": " + err);
    std::uint64_t stored = 0;
    st.check(h5::read_attr(f, "checksum_" + it.name, stored), "cannot read checkpoint " + path + ": no checksum of /" + it.name);
    st.check(global_checksum(buf_h.data(), p, comm) == stored,
             "cannot read checkpoint " + path + ": /" + it.name + " fails its checksum (corrupt file)");
    bufs.push_back(buf_h);
  }
  CheckpointInfo info;
  std::vector<long long> step, ranks;
  st.check(h5::read_attr(f, "time", info.t) && h5::read_attr(f, "step", step) && step.size() == 1 &&
               h5::read_attr(f, "ranks", ranks) && ranks.size() == 1,
           "cannot read checkpoint " + path + ": time/step attributes missing (corrupt file?)");
  info.metadata = read_metadata(f);
  st.raise(comm);
  for (size_t m = 0; m < items.size(); ++m) {
    View1<Real> buf("io::checkpoint_buf", bufs[m].extent(0));
    Kokkos::deep_copy(buf, bufs[m]);
    unpack_box(buf, part_of(g, items[m].family, false).box, items[m].field);
  }
  info.step = long(step[0]);
  info.ranks_written = int(ranks[0]);
  s.t = info.t;
  s.step = info.step;
  Kokkos::fence();
  return info;
}

}  // namespace drum::io
