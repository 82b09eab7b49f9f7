// drum_kokkos: basic types, View aliases and execution spaces, declared once.
//
// Every field is a 3D View indexed (i, j, k) with i (x) fastest in memory on
// every backend: LayoutLeft is named explicitly because Kokkos' default
// layout differs between host (Right) and GPU (Left). 2D scenes use views of
// extent 1 in z and never loop over k beyond 0.
#pragma once

#include <Kokkos_Core.hpp>

namespace drum {

using Real = double;
using Layout = Kokkos::LayoutLeft;
using ExecSpace = Kokkos::DefaultExecutionSpace;
using MemSpace = ExecSpace::memory_space;
using HostSpace = Kokkos::HostSpace;

template <class T>
using View1 = Kokkos::View<T*, Layout, MemSpace>;
template <class T>
using View3 = Kokkos::View<T***, Layout, MemSpace>;
template <class T>
using View4 = Kokkos::View<T****, Layout, MemSpace>;

using ScalarField = View3<Real>;  // cell- or face-centred scalar
using IntField = View3<int>;

// A small fixed-size vector usable in device code.
template <class T, int N>
struct Vec {
  T v[N];
  KOKKOS_INLINE_FUNCTION T& operator[](int a) { return v[a]; }
  KOKKOS_INLINE_FUNCTION const T& operator[](int a) const { return v[a]; }
};
using Real3 = Vec<Real, 3>;
using Int3 = Vec<int, 3>;

}  // namespace drum
