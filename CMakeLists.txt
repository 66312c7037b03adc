cmake_minimum_required(VERSION 3.18)
cmake_policy(SET CMP0110 NEW)
project(liggghts_fj VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# messages name src/... as LIGGGHTS names ./src/..., not the checkout's absolute path (__FILE__, __builtin_FILE)
add_compile_options(-fmacro-prefix-map=${CMAKE_SOURCE_DIR}/=)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FJ_BUILD_TESTS "Build the liggghts-fj tests" ON)
set(FJ_MAX_ELEMENTS 32 CACHE STRING "Most flat-joint elements per bond, 1..32 (a bond stores only its layout's elements)")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(MPI REQUIRED COMPONENTS C)

# ---------------------------------------------------------------- installed LIGGGHTS 3.8.0
find_path(LIGGGHTS_INCLUDE_DIR lammps.h PATH_SUFFIXES liggghts REQUIRED)
find_library(LIGGGHTS_LIBRARY NAMES liggghts REQUIRED)
include(cmake/liggghts_styles.cmake)
fj_generate_contact_style_headers("${LIGGGHTS_INCLUDE_DIR}" "${CMAKE_BINARY_DIR}/liggghts_styles")

set(FJ_WARNINGS -Wall -Wextra -Wpedantic -Wshadow)

# ---------------------------------------------------------------- physics kernel (no LIGGGHTS)
add_library(fj_kernel STATIC src/kernel/layout.cpp src/kernel/law/softening.cpp src/kernel/properties.cpp src/kernel/flatjoint.cpp src/kernel/flatjoint_batch.cpp src/kernel/weibull.cpp
            src/kernel/conduction.cpp src/kernel/bond_store.cpp)
target_include_directories(fj_kernel PUBLIC src/kernel src/common)
target_compile_definitions(fj_kernel PUBLIC FJ_MAX_ELEMENTS=${FJ_MAX_ELEMENTS})
target_link_libraries(fj_kernel PUBLIC Eigen3::Eigen)
# no fused multiply-adds (-march=native or -mfma would allow them): the batched kernel's lanes and
# the one-bond code must round alike (tests/kernel/test_batch.cpp)
target_compile_options(fj_kernel PRIVATE ${FJ_WARNINGS} -ffp-contract=off)
set_target_properties(fj_kernel PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# ---------------------------------------------------------------- static solver (no LIGGGHTS)
include(src/static/static.cmake)

# ---------------------------------------------------------------- LIGGGHTS adapters
add_library(fj_liggghts STATIC
  src/liggghts/register_styles.cpp
  src/liggghts/flatjoint_models_hertz.cpp
  src/liggghts/flatjoint_models_hooke.cpp
  src/liggghts/flatjoint_models_stiffness.cpp
  src/liggghts/flatjoint_adapter.cpp
  src/liggghts/flatjoint_adapter_setup.cpp
  src/liggghts/flatjoint_own_loop.cpp
  src/liggghts/flatjoint_properties.cpp
  src/liggghts/flatjoint_timestep.cpp
  src/liggghts/flatjoint_snap_back.cpp
  src/liggghts/fix_flatjoint_ledger.cpp
  src/liggghts/fix_flatjoint_continuation.cpp
  src/liggghts/fix_flatjoint_bonds.cpp
  src/liggghts/fix_flatjoint_weibull.cpp
  src/liggghts/fix_flatjoint_thermal.cpp
  src/liggghts/fix_flatjoint_temperature.cpp
  src/liggghts/fix_flatjoint_conduction.cpp
  src/liggghts/heat_gran_contacts.cpp
  src/liggghts/fix_damping_local.cpp
  src/liggghts/compute_flatjoint.cpp
  src/liggghts/compute_flatjoint_local.cpp
  src/liggghts/flatjoint_stiffness.cpp)
target_include_directories(fj_liggghts PUBLIC src/liggghts)
target_include_directories(fj_liggghts SYSTEM PRIVATE "${CMAKE_BINARY_DIR}/liggghts_styles")
target_compile_definitions(fj_liggghts PUBLIC OMPI_SKIP_MPICXX)
target_link_libraries(fj_liggghts PUBLIC fj_kernel fj_static fj_whole_file "${LIGGGHTS_LIBRARY}" MPI::MPI_C)
# the library's own warnings are not ours: its headers are system headers here
target_include_directories(fj_liggghts SYSTEM PUBLIC "${LIGGGHTS_INCLUDE_DIR}")
# -Wno-maybe-uninitialized: GCC 12 reports it inside LIGGGHTS header code inlined here
target_compile_options(fj_liggghts PRIVATE ${FJ_WARNINGS} -Wno-pedantic -Wno-shadow -Wno-maybe-uninitialized)
set_target_properties(fj_liggghts PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

add_executable(liggghts-fj src/main.cpp src/error_interpose.cpp)
target_link_libraries(liggghts-fj PRIVATE fj_liggghts)
target_include_directories(liggghts-fj SYSTEM PRIVATE "${LIGGGHTS_INCLUDE_DIR}")
target_compile_options(liggghts-fj PRIVATE ${FJ_WARNINGS})
set_target_properties(liggghts-fj PROPERTIES CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

if(FJ_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

add_executable(fj_kernel_bench bench/kernel_bench.cpp)
target_link_libraries(fj_kernel_bench PRIVATE fj_kernel)
# the law's lanes side by side, with xsimd's AVX2 batch where libxsimd-dev is installed (bench/README.md)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_executable(fj_lanes_bench bench/lanes_bench.cpp)
  target_link_libraries(fj_lanes_bench PRIVATE fj_kernel)
  target_compile_options(fj_lanes_bench PRIVATE -mavx2 -mno-fma -ffp-contract=off)
  find_path(XSIMD_INCLUDE_DIR xsimd/xsimd.hpp)
  if(XSIMD_INCLUDE_DIR)
    target_compile_definitions(fj_lanes_bench PRIVATE FJ_WITH_XSIMD)
    target_include_directories(fj_lanes_bench SYSTEM PRIVATE "${XSIMD_INCLUDE_DIR}")
  endif()
endif()
# the Weibull draws against their law: p-values over seeds and tag patterns (bench/README.md)
add_executable(fj_weibull_stats bench/weibull_stats.cpp)
target_include_directories(fj_weibull_stats PRIVATE tests/kernel)
target_link_libraries(fj_weibull_stats PRIVATE fj_kernel)

# ---------------------------------------------------------------- post-processing tools, specimen generation, calibration
include(post/post.cmake)
