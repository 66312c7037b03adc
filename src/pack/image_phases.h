// Phases from a segmented 3D image (issue 31): a raw array of one-byte voxel labels (x fastest,
// then y, then z; as written by most segmentation tools' "raw" export), its dimensions and its
// voxel size, placed with its corner at `origin` in the packing's frame. Each sphere takes the
// phase of the voxel that holds its centre, as the LIGGGHTS atom type label + 1 (label 0 ->
// type 1). No LIGGGHTS types.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "packing.h"

namespace fj::pack {

struct VoxelImage {
  std::array<int, 3> dims{0, 0, 0};          // voxels per axis
  double voxel = 0;                          // edge of a voxel [m]
  std::array<double, 3> origin{0, 0, 0};     // corner of voxel (0, 0, 0) [m]
  std::vector<std::uint8_t> labels;          // dims[0] * dims[1] * dims[2], x fastest
  std::uint8_t at(int i, int j, int k) const {
    return labels[static_cast<std::size_t>(i) + static_cast<std::size_t>(dims[0]) * (j + static_cast<std::size_t>(dims[1]) * k)];
  }
};

// Largest label: the data file's atom types are 1..kMaxLabel + 1.
constexpr int kMaxLabel = 63;

// Message naming the value and its range, or "" (dims 1..4096 each, voxel > 0 and finite).
std::string validate_image(const std::array<int, 3>& dims, double voxel);

// The image in `path`; throws std::runtime_error naming the file when it cannot be read, its size
// is not dims[0] dims[1] dims[2] bytes, or a label exceeds kMaxLabel.
VoxelImage read_raw_image(const std::string& path, const std::array<int, 3>& dims, double voxel,
                          const std::array<double, 3>& origin);

struct ImageReport {
  std::vector<int> spheres;        // per label: spheres that took it
  std::vector<double> volume;      // per label: their solid volume over the whole solid volume
  std::vector<double> voxels;      // per label: voxel fraction of the image
  int outside = 0;                 // spheres whose centre lies outside the image
};

// Gives each sphere the type 1 + the label of the voxel holding its centre; throws
// std::runtime_error when a centre lies outside the image (the image must cover the specimen).
ImageReport assign_image_phases(Packing& p, const VoxelImage& image);

}  // namespace fj::pack
