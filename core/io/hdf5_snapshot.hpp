// Field snapshots for ParaView: fields/snap_NNNNN.h5 + fields.xdmf.
//
// Each snapshot holds the interior cells of any set of named cell fields as
// datasets of shape (nz, ny, nx) (C order, x fastest as in memory; 2D: nz =
// 1) and optionally the cell-centred velocity, averaged from the two faces
// of each family, as (nz, ny, nx, 3) (w = 0 in 2D). Every rank writes its
// block as a hyperslab at its Grid offset with collective MPI-IO transfers
// (parallel HDF5). The file is written under a temporary name and renamed
// by rank 0 once every rank has closed it; fields.xdmf (a temporal
// collection of 3DCoRectMesh grids, one per snapshot, node origin and
// spacing in ZYX order; 2D is one layer of cells) is rewritten atomically
// after each snapshot, so ParaView always opens a consistent series.
#pragma once

#include <mpi.h>

#include <string>
#include <vector>

#include "core/decomposition.hpp"

namespace drum::io {

struct NamedField {
  std::string name;
  ScalarField field;  // cell-centred, sized by the local Grid (ghosts included)
};

class SnapshotWriter {
 public:
  // Collective. Creates out_dir/fields. With first_index > 0 (restart),
  // snapshots 0 .. first_index-1 found on disk are re-listed in fields.xdmf.
  SnapshotWriter(std::string out_dir, MPI_Comm comm, const Grid& local, int first_index = 0);
  SnapshotWriter(std::string out_dir, const Decomposition& d, int first_index = 0)
      : SnapshotWriter(std::move(out_dir), d.comm(), d.local_grid(), first_index) {}

  // Collective: writes the next snapshot at time t; returns its path.
  // Throws IoError on every rank alike if any rank failed; the previous
  // snapshots and fields.xdmf are left as they were.
  std::string write(double t, const std::vector<NamedField>& cells, const FaceField* u = nullptr,
                    const std::string& velocity_name = "u");

  int next_index() const { return next_; }
  std::string xdmf_path() const { return out_dir_ + "/fields.xdmf"; }
  static std::string snapshot_name(int index);  // "snap_00042.h5"

 private:
  struct Entry {
    int index = 0;
    double t = 0;
    std::vector<std::string> scalars;
    std::string vector;  // empty: no velocity
  };
  std::string xdmf_text() const;
  void relist(int first_index);

  std::string out_dir_;
  MPI_Comm comm_;
  Grid grid_;
  int rank_ = 0;
  int next_ = 0;
  std::vector<Entry> entries_;  // rank 0 only
};

}  // namespace drum::io
