// HDF5 plumbing for the parallel writers (see hdf5_util.hpp).
#include "core/io/hdf5_util.hpp"

#include "core/io/atomic_file.hpp"

namespace drum::io::h5 {

Id& Id::operator=(Id&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = -1;
  }
  return *this;
}

bool Id::reset() {
  bool ok = true;
  if (id_ >= 0 && close_) ok = close_(id_) >= 0;
  id_ = -1;
  return ok;
}

Quiet::Quiet() {
  H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

Quiet::~Quiet() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

bool Status::check(bool cond, const std::string& what) {
  if (!cond && ok_) {
    ok_ = false;
    msg_ = what;
  }
  return cond;
}

void Status::raise(MPI_Comm comm) const {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  int first = ok_ ? size : rank;
  MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_INT, MPI_MIN, comm);
  if (first == size) return;
  std::string msg = msg_;
  int len = int(msg.size());
  MPI_Bcast(&len, 1, MPI_INT, first, comm);
  msg.resize(size_t(len));
  MPI_Bcast(&msg[0], len, MPI_CHAR, first, comm);
  throw IoError(msg);
}

namespace {

// File access through MPI-IO on a communicator without a process topology:
// Open MPI's OMPIO corrupts collective transfers on Cartesian communicators
// (open-mpi/ompi#12718, seen here with 4 ranks), and HDF5 needs none.
Id mpio_access(MPI_Comm comm) {
  Id fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm plain = MPI_COMM_NULL;
  MPI_Comm_split(comm, 0, rank, &plain);
  H5Pset_fapl_mpio(fapl.get(), plain, MPI_INFO_NULL);  // HDF5 keeps its own duplicate
  MPI_Comm_free(&plain);
  return fapl;
}

}  // namespace

Id create_file(const std::string& path, MPI_Comm comm, hsize_t userblock) {
  Id fapl = mpio_access(comm);
  Id fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
  if (userblock > 0 && H5Pset_userblock(fcpl.get(), userblock) < 0) return Id();
  return Id(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), H5Fclose);
}

Id open_file(const std::string& path, MPI_Comm comm) {
  Id fapl = mpio_access(comm);
  return Id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get()), H5Fclose);
}

size_t Box::elements() const {
  size_t n = 1;
  for (int a = 0; a < rank; ++a) n *= size_t(count[a]);
  return n;
}

Box make_box(Int3 extent, Int3 start, Int3 count, int ncomp) {
  Box b;
  b.rank = ncomp > 1 ? 4 : 3;
  for (int a = 0; a < 3; ++a) {  // file axis 0 is z
    b.global[2 - a] = hsize_t(extent[a]);
    b.start[2 - a] = hsize_t(start[a]);
    b.count[2 - a] = hsize_t(count[a]);
  }
  if (ncomp > 1) {
    b.global[3] = b.count[3] = hsize_t(ncomp);
    b.start[3] = 0;
  }
  return b;
}

namespace {

Id collective_xfer() {
  Id dxpl(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
  H5Pset_dxpl_mpio(dxpl.get(), H5FD_MPIO_COLLECTIVE);
  return dxpl;
}

// File and memory dataspaces of one rank's hyperslab.
bool select(hid_t dset, const Box& box, Id& file_space, Id& mem_space) {
  file_space = Id(H5Dget_space(dset), H5Sclose);
  mem_space = Id(H5Screate_simple(box.rank, box.count, nullptr), H5Sclose);
  if (!file_space.valid() || !mem_space.valid()) return false;
  return H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, box.start, nullptr, box.count, nullptr) >= 0;
}

}  // namespace

bool write_doubles(hid_t file, const std::string& name, const Box& box, const double* data) {
  Id space(H5Screate_simple(box.rank, box.global, nullptr), H5Sclose);
  Id dset(H5Dcreate2(file, name.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
          H5Dclose);
  Id fs, ms;
  const bool sel = select(dset.get(), box, fs, ms);
  Id dxpl = collective_xfer();
  const herr_t rc = H5Dwrite(dset.get(), H5T_NATIVE_DOUBLE, ms.get(), fs.get(), dxpl.get(), data);
  return dset.valid() && sel && rc >= 0;
}

bool read_doubles(hid_t file, const std::string& name, const Box& box, double* data, std::string* err) {
  // Every rank takes the same branch: the file and the expected shape are
  // the same everywhere, so collective calls stay matched.
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0) {
    *err = "has no dataset /" + name;
    return false;
  }
  Id dset(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
  Id space(H5Dget_space(dset.get()), H5Sclose);
  hsize_t dims[4] = {0, 0, 0, 0};
  const int rank = H5Sget_simple_extent_ndims(space.get());
  bool same = rank == box.rank;
  if (same) H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  for (int a = 0; same && a < box.rank; ++a) same = dims[a] == box.global[a];
  if (!same) {
    std::string shape;
    for (int a = 0; a < rank && a < 4; ++a) shape += (a ? "x" : "") + std::to_string(dims[a]);
    std::string want;
    for (int a = 0; a < box.rank; ++a) want += (a ? "x" : "") + std::to_string(box.global[a]);
    *err = "dataset /" + name + " has shape " + shape + ", this grid needs " + want;
    return false;
  }
  Id fs, ms;
  const bool sel = select(dset.get(), box, fs, ms);
  Id dxpl = collective_xfer();
  if (!sel || H5Dread(dset.get(), H5T_NATIVE_DOUBLE, ms.get(), fs.get(), dxpl.get(), data) < 0) {
    *err = "cannot read dataset /" + name + " (file truncated or corrupt?)";
    return false;
  }
  return true;
}

bool write_text(hid_t file, const std::string& name, const std::string& text_in, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const std::string text = broadcast(text_in, comm);
  const hsize_t n = text.size();
  Id space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Id dset(H5Dcreate2(file, name.c_str(), H5T_NATIVE_CHAR, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
          H5Dclose);
  Id fs(H5Dget_space(dset.get()), H5Sclose);
  const hsize_t mine = rank == 0 ? n : 0;
  Id ms(H5Screate_simple(1, &mine, nullptr), H5Sclose);
  if (rank != 0 || n == 0) {
    H5Sselect_none(fs.get());
    H5Sselect_none(ms.get());
  }
  Id dxpl = collective_xfer();
  const herr_t rc = H5Dwrite(dset.get(), H5T_NATIVE_CHAR, ms.get(), fs.get(), dxpl.get(), text.data());
  return dset.valid() && rc >= 0;
}

bool read_text(hid_t file, const std::string& name, std::string& text) {
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0) return false;
  Id dset(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
  Id space(H5Dget_space(dset.get()), H5Sclose);
  if (H5Sget_simple_extent_ndims(space.get()) != 1) return false;
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space.get(), &n, nullptr);
  text.assign(size_t(n), '\0');
  if (n == 0) return true;
  return H5Dread(dset.get(), H5T_NATIVE_CHAR, H5S_ALL, H5S_ALL, H5P_DEFAULT, &text[0]) >= 0;
}

namespace {

bool write_attr_raw(hid_t obj, const std::string& name, hid_t type, hsize_t n, const void* data) {
  Id space(n == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose);
  Id attr(H5Acreate2(obj, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  return attr.valid() && H5Awrite(attr.get(), type, data) >= 0;
}

// Opens an attribute and returns its element count (-1 if absent).
long open_attr(hid_t obj, const std::string& name, Id& attr) {
  if (H5Aexists(obj, name.c_str()) <= 0) return -1;
  attr = Id(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose);
  Id space(H5Aget_space(attr.get()), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  return attr.valid() && n >= 0 ? long(n) : -1;
}

}  // namespace

bool write_attr(hid_t obj, const std::string& name, double v) {
  return write_attr_raw(obj, name, H5T_NATIVE_DOUBLE, 0, &v);
}
bool write_attr(hid_t obj, const std::string& name, std::uint64_t v) {
  return write_attr_raw(obj, name, H5T_NATIVE_UINT64, 0, &v);
}
bool write_attr(hid_t obj, const std::string& name, const std::vector<long long>& v) {
  return write_attr_raw(obj, name, H5T_NATIVE_LLONG, v.size(), v.data());
}
bool write_attr(hid_t obj, const std::string& name, const std::string& v) {
  Id type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), v.size() + 1);
  H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
  return write_attr_raw(obj, name, type.get(), 0, v.c_str());
}

bool read_attr(hid_t obj, const std::string& name, double& v) {
  Id attr;
  return open_attr(obj, name, attr) == 1 && H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v) >= 0;
}
bool read_attr(hid_t obj, const std::string& name, std::uint64_t& v) {
  Id attr;
  return open_attr(obj, name, attr) == 1 && H5Aread(attr.get(), H5T_NATIVE_UINT64, &v) >= 0;
}
bool read_attr(hid_t obj, const std::string& name, std::vector<long long>& v) {
  Id attr;
  const long n = open_attr(obj, name, attr);
  if (n < 0) return false;
  v.assign(size_t(n), 0);
  return n == 0 || H5Aread(attr.get(), H5T_NATIVE_LLONG, v.data()) >= 0;
}
bool read_attr(hid_t obj, const std::string& name, std::string& v) {
  Id attr;
  if (open_attr(obj, name, attr) != 1) return false;
  Id type(H5Aget_type(attr.get()), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0) return false;
  std::string buf(H5Tget_size(type.get()), '\0');
  if (H5Aread(attr.get(), type.get(), &buf[0]) < 0) return false;
  v = buf.substr(0, buf.find('\0'));
  return true;
}

bool has_attr(hid_t obj, const std::string& name) { return H5Aexists(obj, name.c_str()) > 0; }

std::string broadcast(const std::string& s, MPI_Comm comm) {
  std::string out = s;
  long len = long(out.size());
  MPI_Bcast(&len, 1, MPI_LONG, 0, comm);
  out.resize(size_t(len));
  if (len > 0) MPI_Bcast(&out[0], int(len), MPI_CHAR, 0, comm);
  return out;
}

}  // namespace drum::io::h5
