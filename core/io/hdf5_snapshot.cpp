// Parallel HDF5 snapshots and the XDMF index (see hdf5_snapshot.hpp).
#include "core/io/hdf5_snapshot.hpp"

#include <unistd.h>

#include <cstdio>
#include <sstream>

#include "core/io/atomic_file.hpp"
#include "core/io/hdf5_util.hpp"
#include "core/io/json_writer.hpp"
#include "core/io/pack_block.hpp"

namespace drum::io {
namespace {

std::string join_names(const std::vector<std::string>& v) {
  std::string s;
  for (size_t n = 0; n < v.size(); ++n) s += (n ? "," : "") + v[n];
  return s;
}

std::vector<std::string> split_names(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

// Packs, mirrors and writes one block; collective.
bool write_block(hid_t file, const std::string& name, const h5::Box& box, const View1<Real>& buf) {
  const auto buf_h = Kokkos::create_mirror_view_and_copy(HostSpace(), buf);
  return h5::write_doubles(file, name, box, buf_h.data());
}

}  // namespace

std::string SnapshotWriter::snapshot_name(int index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "snap_%05d.h5", index);
  return buf;
}

SnapshotWriter::SnapshotWriter(std::string out_dir, MPI_Comm comm, const Grid& local, int first_index)
    : out_dir_(std::move(out_dir)), comm_(comm), grid_(local), next_(first_index) {
  MPI_Comm_rank(comm_, &rank_);
  h5::Status st;
  if (rank_ == 0) {
    try {
      ensure_directory(out_dir_ + "/fields");
      if (first_index > 0) relist(first_index);
    } catch (const IoError& e) {
      st.check(false, e.what());
    }
  }
  st.raise(comm_);
}

void SnapshotWriter::relist(int first_index) {
  h5::Quiet quiet;
  for (int i = 0; i < first_index; ++i) {
    const std::string path = out_dir_ + "/fields/" + snapshot_name(i);
    if (::access(path.c_str(), R_OK) != 0) continue;
    h5::Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    Entry e;
    e.index = i;
    std::string scalars;
    if (!file.valid() || !h5::read_attr(file.get(), "time", e.t) || !h5::read_attr(file.get(), "scalars", scalars) ||
        !h5::read_attr(file.get(), "vector", e.vector))
      throw IoError("cannot re-list snapshot " + path + ": not a drum_kokkos snapshot (truncated or corrupt?)");
    e.scalars = split_names(scalars);
    entries_.push_back(e);
  }
}

std::string SnapshotWriter::write(double t, const std::vector<NamedField>& cells, const FaceField* u,
                                  const std::string& velocity_name) {
  const Grid g = grid_;
  const std::string name = snapshot_name(next_);
  const std::string path = out_dir_ + "/fields/" + name;
  long pid0 = long(::getpid());
  MPI_Bcast(&pid0, 1, MPI_LONG, 0, comm_);  // one temporary name on every rank
  const std::string tmp = temp_name(path, pid0);

  Entry entry;
  entry.index = next_;
  entry.t = t;
  h5::Status st;
  if (rank_ == 0) {  // a full disk is caught before HDF5 writes (see space_problem)
    const unsigned long long bytes =
        8ull * (unsigned long long)(g.n_global[0]) * (unsigned long long)(g.n_global[1]) *
            (unsigned long long)(g.n_global[2]) * (cells.size() + (u ? 3 : 0)) + 16384 + 4096 * (cells.size() + 1);
    const std::string full = space_problem(out_dir_ + "/fields", bytes);
    st.check(full.empty(), "cannot write snapshot " + path + ": " + full + " (it needs about " +
                               std::to_string(bytes / 1024) + " KiB)");
  }
  st.raise(comm_);
  {
    h5::Quiet quiet;
    h5::Id file = h5::create_file(tmp, comm_);
    st.check(file.valid(), "cannot create snapshot " + tmp);
    const h5::Box box = h5::make_box(g.n_global, g.offset, g.n);
    View1<Real> buf("io::snapshot_buf", size_t(g.interior_cells()) * (u ? 3 : 1));
    for (const auto& f : cells) {
      pack_box(f.field, g.cells(), buf);
      st.check(write_block(file.get(), f.name, box, buf), "cannot write dataset " + f.name + " of " + path);
      entry.scalars.push_back(f.name);
    }
    if (u) {
      pack_cell_velocity(*u, g, buf);
      const h5::Box vbox = h5::make_box(g.n_global, g.offset, g.n, 3);
      st.check(write_block(file.get(), velocity_name, vbox, buf), "cannot write velocity of " + path);
      entry.vector = velocity_name;
    }
    st.check(h5::write_attr(file.get(), "time", t), "cannot write time of " + path);
    st.check(h5::write_attr(file.get(), "scalars", join_names(entry.scalars)), "cannot write attributes of " + path);
    st.check(h5::write_attr(file.get(), "vector", entry.vector), "cannot write attributes of " + path);
    st.check(file.reset(), "cannot close snapshot " + tmp + " (disk full?)");
  }
  MPI_Barrier(comm_);  // every rank has closed the file
  h5::Status agreed;
  try {
    st.raise(comm_);
  } catch (const IoError&) {
    if (rank_ == 0) ::unlink(tmp.c_str());
    throw;
  }
  if (rank_ == 0) {
    try {
      commit_temp_file(tmp, path);
      entries_.push_back(entry);
      write_file_atomic(xdmf_path(), xdmf_text());
    } catch (const IoError& e) {
      agreed.check(false, e.what());
    }
  }
  agreed.raise(comm_);
  ++next_;
  return path;
}

std::string SnapshotWriter::xdmf_text() const {
  const Grid& g = grid_;
  const int nx = g.n_global[0], ny = g.n_global[1], nz = g.n_global[2];
  const std::string cell_dims = std::to_string(nz) + " " + std::to_string(ny) + " " + std::to_string(nx);
  const std::string node_dims = std::to_string(nz + 1) + " " + std::to_string(ny + 1) + " " + std::to_string(nx + 1);
  const std::string origin = json_number(g.dim == 3 ? g.origin[2] : 0.0) + " " + json_number(g.origin[1]) + " " +
                             json_number(g.origin[0]);
  const std::string spacing = json_number(g.h) + " " + json_number(g.h) + " " + json_number(g.h);
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"drum\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const Entry& e : entries_) {
    const std::string file = "fields/" + snapshot_name(e.index);
    x << "   <Grid Name=\"" << snapshot_name(e.index).substr(0, 10) << "\" GridType=\"Uniform\">\n"
      << "    <Time Value=\"" << json_number(e.t) << "\"/>\n"
      << "    <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" << node_dims << "\"/>\n"
      << "    <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
      << "     <DataItem Name=\"Origin\" Format=\"XML\" NumberType=\"Float\" Precision=\"8\" Dimensions=\"3\">" << origin
      << "</DataItem>\n"
      << "     <DataItem Name=\"Spacing\" Format=\"XML\" NumberType=\"Float\" Precision=\"8\" Dimensions=\"3\">"
      << spacing << "</DataItem>\n    </Geometry>\n";
    const auto attribute = [&](const std::string& name, const char* type, const std::string& dims) {
      x << "    <Attribute Name=\"" << name << "\" AttributeType=\"" << type << "\" Center=\"Cell\">\n"
        << "     <DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"8\" Dimensions=\"" << dims << "\">" << file
        << ":/" << name << "</DataItem>\n    </Attribute>\n";
    };
    for (const auto& s : e.scalars) attribute(s, "Scalar", cell_dims);
    if (!e.vector.empty()) attribute(e.vector, "Vector", cell_dims + " 3");
    x << "   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  return x.str();
}

}  // namespace drum::io
