cmake_minimum_required(VERSION 3.20)
project(scree VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SCREE_WITH_CUDA "Build the CUDA backend when nvcc is found" ON)
option(SCREE_WITH_GEOMETRY "Build geometry/ and gencase mesh support (assimp, CGAL, OpenVDB)" ON)
option(SCREE_WITH_POSTPROC "Build postproc (VTK)" ON)
option(SCREE_WITH_MPI "Build the MPI domain decomposition when MPI is found (docs/distributed.md)" ON)
option(SCREE_SOLVER_ONLY "Build only the solver (for machines with nothing but a compiler and CUDA)" OFF)
option(SCREE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CUDA_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

if(SCREE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer targets (tests/fuzz, docs/reliability.md): clang only; everything is instrumented for
# coverage and checked by ASan and UBSan. Configure with -DSCREE_WITH_GEOMETRY=OFF
# -DSCREE_WITH_POSTPROC=OFF -DSCREE_WITH_CUDA=OFF -DSCREE_TEST_DIRECTORIES=fuzz (scripts/fuzz.sh).
option(SCREE_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(SCREE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SCREE_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++ "
                        "-DCMAKE_C_COMPILER=clang); libFuzzer is part of clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(SCREE_SOLVER_ONLY)
  set(SCREE_WITH_GEOMETRY OFF)
  set(SCREE_WITH_POSTPROC OFF)
endif()

# Order matters on Debian 12: TBB's own config first, or VTK's FindTBB clashes with OpenVDB's.
if(NOT SCREE_SOLVER_ONLY)
  find_package(TBB CONFIG QUIET)
endif()

find_package(OpenMP REQUIRED)
# MPI for the domain decomposition (solver/distributed); a build without it runs one rank.
if(SCREE_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()

# CUDA backend: only when nvcc exists. The CPU backend never depends on it.
set(SCREE_HAVE_CUDA OFF)
if(SCREE_WITH_CUDA)
  include(CheckLanguage)
  if(NOT CMAKE_CUDA_COMPILER AND EXISTS /usr/local/cuda/bin/nvcc)
    set(CMAKE_CUDA_COMPILER /usr/local/cuda/bin/nvcc)
  endif()
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
      set(CMAKE_CUDA_ARCHITECTURES 90)
    endif()
    enable_language(CUDA)
    set(SCREE_HAVE_CUDA ON)
  endif()
endif()
message(STATUS "Scree: CUDA backend ${SCREE_HAVE_CUDA}")

enable_testing()

add_subdirectory(solver)
if(NOT SCREE_SOLVER_ONLY)
  if(SCREE_WITH_GEOMETRY AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/geometry/CMakeLists.txt)
    add_subdirectory(geometry)
  endif()
endif()
# postproc before gencase: gencase writes its case preview with postproc's VTK writer when the
# scree_postproc_core target exists. Without SCREE_WITH_POSTPROC (solver-only trees) only its
# VTK-free sampling library builds, for scree-measure.
add_subdirectory(postproc)
if(NOT SCREE_SOLVER_ONLY)
  add_subdirectory(gencase)
endif()
add_subdirectory(validation)
add_subdirectory(tests)
