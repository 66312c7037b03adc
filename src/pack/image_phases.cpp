#include "image_phases.h"

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace fj::pack {

std::string validate_image(const std::array<int, 3>& dims, double voxel) {
  for (int a = 0; a < 3; ++a)
    if (dims[a] < 1 || dims[a] > 4096)
      return "image-dims " + std::to_string(dims[a]) + " along " + "xyz"[a] + ": allowed 1..4096 voxels";
  if (!(voxel > 0) || !std::isfinite(voxel)) return "voxel " + std::to_string(voxel) + ": must be > 0 m";
  return "";
}

VoxelImage read_raw_image(const std::string& path, const std::array<int, 3>& dims, double voxel,
                          const std::array<double, 3>& origin) {
  VoxelImage im;
  im.dims = dims;
  im.voxel = voxel;
  im.origin = origin;
  const std::size_t n = static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw std::runtime_error(path + ": cannot read the image");
  const std::streamoff size = in.tellg();
  if (size != static_cast<std::streamoff>(n))
    throw std::runtime_error(path + ": " + std::to_string(size) + " bytes, where " + std::to_string(dims[0]) + " x " +
                             std::to_string(dims[1]) + " x " + std::to_string(dims[2]) + " one-byte voxels are " +
                             std::to_string(n));
  im.labels.resize(n);
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(im.labels.data()), static_cast<std::streamsize>(n)))
    throw std::runtime_error(path + ": the image could not be read whole");
  for (std::size_t v = 0; v < n; ++v)
    if (im.labels[v] > kMaxLabel)
      throw std::runtime_error(path + ": voxel " + std::to_string(v) + " has the label " + std::to_string(im.labels[v]) +
                               ": allowed 0.." + std::to_string(kMaxLabel));
  return im;
}

ImageReport assign_image_phases(Packing& p, const VoxelImage& image) {
  ImageReport r;
  r.spheres.assign(kMaxLabel + 1, 0);
  r.volume.assign(kMaxLabel + 1, 0.0);
  r.voxels.assign(kMaxLabel + 1, 0.0);
  for (std::uint8_t l : image.labels) r.voxels[l] += 1.0 / static_cast<double>(image.labels.size());
  double total = 0;
  for (Sphere& s : p.spheres) {
    std::array<int, 3> v{};
    for (int a = 0; a < 3; ++a) {
      v[a] = static_cast<int>(std::floor((s.x[a] - image.origin[a]) / image.voxel));  // the voxel holding the centre
      if (v[a] < 0 || v[a] >= image.dims[a]) ++r.outside;
    }
    if (r.outside > 0)
      throw std::runtime_error("a sphere centre at (" + std::to_string(s.x[0]) + ", " + std::to_string(s.x[1]) + ", " +
                               std::to_string(s.x[2]) + ") m lies outside the image; give an image that covers the specimen");
    const int label = image.at(v[0], v[1], v[2]);
    s.type = label + 1;
    ++r.spheres[label];
    r.volume[label] += sphere_volume(s.r);
    total += sphere_volume(s.r);
  }
  for (double& f : r.volume) f = total > 0 ? f / total : 0;
  // only the labels used: the vectors end at the largest label present in the image or the spheres
  int last = 0;
  for (int l = 0; l <= kMaxLabel; ++l)
    if (r.spheres[l] > 0 || r.voxels[l] > 0) last = l;
  r.spheres.resize(last + 1);
  r.volume.resize(last + 1);
  r.voxels.resize(last + 1);
  return r;
}

}  // namespace fj::pack
