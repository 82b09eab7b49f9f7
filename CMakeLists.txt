# drum_kokkos: continuum granular flow in rotating drums (Kokkos + MPI).
cmake_minimum_required(VERSION 3.16)
project(drum_kokkos LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# ASan + UBSan for every target built here (tests/sanitize.sh builds
# build-asan/ with it). UBSan findings abort (-fno-sanitize-recover) so a
# test cannot pass with a report in its log. Third-party libraries (Kokkos,
# Open MPI, HDF5) stay uninstrumented.
option(DRUM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
if(DRUM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- Kokkos: Debian's 3.4.1 (Trilinos) or an upstream Kokkos 4 via Kokkos_ROOT.
find_package(Kokkos REQUIRED)
if(TARGET Kokkos::kokkos)
  set(DRUM_KOKKOS_TARGET Kokkos::kokkos)
elseif(TARGET kokkos)
  set(DRUM_KOKKOS_TARGET kokkos)
else()
  message(FATAL_ERROR "Kokkos found but no Kokkos::kokkos target")
endif()
# Debian's Trilinos-built Kokkos target points at a wrong include directory:
# repair it from Kokkos_INCLUDE_DIRS (DESIGN.md, dependencies).
if(Kokkos_INCLUDE_DIRS)
  get_target_property(_kk_aliased ${DRUM_KOKKOS_TARGET} ALIASED_TARGET)
  if(_kk_aliased)
    set(_kk_real ${_kk_aliased})
  else()
    set(_kk_real ${DRUM_KOKKOS_TARGET})
  endif()
  get_target_property(_kk_imported ${_kk_real} IMPORTED)
  if(_kk_imported)
    set_target_properties(${_kk_real} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${Kokkos_INCLUDE_DIRS}")
  endif()
endif()

find_package(MPI REQUIRED COMPONENTS C CXX)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "drum_kokkos needs a parallel HDF5 (Debian: libhdf5-openmpi-dev)")
endif()
find_package(fmt REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(PNG REQUIRED)

add_library(drum_warnings INTERFACE)
target_compile_options(drum_warnings INTERFACE -Wall -Wextra)

add_subdirectory(kernels)
add_subdirectory(core)
add_subdirectory(drivers)
add_subdirectory(perf)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
