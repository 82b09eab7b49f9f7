// Owner of the multigrid hierarchy's fields: on host memory each field is
// placed on whole transparent huge pages.
//
// Why: the hierarchy is fresh memory, and the first touch of every 4 KiB
// page is a page fault. On the VMs these benchmarks run on a fault costs
// ~12 us (first touch of 100 MiB: 0.3 GB/s, a second pass 22 GB/s), so
// building the hierarchy of 2D N = 1024 (~130 MB) took 0.4 s of a 0.44 s
// setup (perf/README.md). Each field is an unmanaged View into its own
// block, padded by two 2 MiB pages so that the field spans whole 2 MiB-
// aligned pages, which are advised MADV_HUGEPAGE (THP is "madvise" on
// Debian) before the first touch: one fault per 2 MiB. The padding is
// virtual memory only (never touched). The advice is a hint: where the
// kernel has no huge page free it falls back to 4 KiB pages, with the same
// contents. Fields under 1 MiB (coarse levels, small grids), all fields
// without `huge`, and device memory (CUDA) are plain managed Views.
//
// The fields live as long as this object (the solver): Views copied out of
// the hierarchy must not outlive it.
#pragma once

#include <string>
#include <vector>

#include "core/grid.hpp"

namespace drum::pressure {

class LevelFields {
 public:
  explicit LevelFields(bool huge = true) : huge_(huge) {}
  // Zero-initialised cell / face-family-f field of g (the shapes of
  // make_cell_field / make_face_field).
  ScalarField cell(const Grid& g, const std::string& label);
  ScalarField face(const Grid& g, int f, const std::string& label);

 private:
  ScalarField make(const std::string& label, int n0, int n1, int n2);
  bool huge_;
  std::vector<View1<Real>> blocks_;
};

}  // namespace drum::pressure
