// FNV-1a, 64-bit (Fowler, Noll, Vo): a content signature for parameters and files. Not
// cryptographic; used to tell "the same" from "changed".
#pragma once

#include <cstddef>
#include <cstdint>

namespace fj {

constexpr std::uint64_t kFnvBasis = 14695981039346656037ull;  // 0xcbf29ce484222325, the 64-bit offset basis

inline std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h = kFnvBasis) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

// The top 52 bits, odd, as a double: exact in a restart file or a per-atom array, never 0.
inline double signature52(std::uint64_t h) { return static_cast<double>((h >> 12) | 1); }

}  // namespace fj
