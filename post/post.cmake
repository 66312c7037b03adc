# Included from the top-level CMakeLists.txt (targets land in the top build directory).
# ---------------------------------------------------------------- post-processing tools
find_package(CLI11 REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
add_executable(fj_bonds post/fj_bonds.cpp)
target_link_libraries(fj_bonds PRIVATE fjpost_lib CLI11::CLI11 ${VTK_LIBRARIES})
target_compile_options(fj_bonds PRIVATE ${FJ_WARNINGS})

find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
add_library(fjpost_lib STATIC post/lib/readers.cpp post/lib/analysis.cpp post/lib/plot.cpp post/lib/bounds.cpp post/lib/calibrate.cpp
                             post/lib/output.cpp)
target_include_directories(fjpost_lib PUBLIC post/lib)
target_link_libraries(fjpost_lib PUBLIC PkgConfig::PLPLOT Eigen3::Eigen)
target_compile_options(fjpost_lib PRIVATE ${FJ_WARNINGS})
add_executable(fjpost post/fjpost.cpp)
target_link_libraries(fjpost PRIVATE fjpost_lib CLI11::CLI11 ${VTK_LIBRARIES})
target_compile_options(fjpost PRIVATE ${FJ_WARNINGS})
add_executable(fj_plot post/fj_plot.cpp)
target_link_libraries(fj_plot PRIVATE fjpost_lib CLI11::CLI11)
target_compile_options(fj_plot PRIVATE ${FJ_WARNINGS})

add_executable(fj_lattice tools/fj_lattice.cpp)
target_compile_options(fj_lattice PRIVATE ${FJ_WARNINGS})

# ---------------------------------------------------------------- specimen generation (no LIGGGHTS)
add_library(fj_pack_lib STATIC src/pack/packing.cpp src/pack/phases.cpp)
target_include_directories(fj_pack_lib PUBLIC src/pack)
target_compile_options(fj_pack_lib PRIVATE ${FJ_WARNINGS})
add_executable(fj_pack tools/fj_pack.cpp)
target_link_libraries(fj_pack PRIVATE fj_pack_lib fjpost_lib CLI11::CLI11)
target_compile_options(fj_pack PRIVATE ${FJ_WARNINGS})

# fjcalibrate: runs the example decks to calibrate local parameters (docs/fjcalibrate.md)
add_executable(fjcalibrate tools/fjcalibrate.cpp)
target_link_libraries(fjcalibrate PRIVATE fjpost_lib CLI11::CLI11)
target_compile_definitions(fjcalibrate PRIVATE FJ_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_include_directories(fjcalibrate PRIVATE src/kernel)  # fnv1a.h
target_compile_options(fjcalibrate PRIVATE ${FJ_WARNINGS})
add_executable(fj_bounds post/fj_bounds.cpp)
target_link_libraries(fj_bounds PRIVATE fjpost_lib CLI11::CLI11)
target_compile_options(fj_bounds PRIVATE ${FJ_WARNINGS})
