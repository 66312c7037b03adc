// The number types the law is written on (law/number.inl), in namespace fj::law.
#pragma once

#include <cmath>
#include <type_traits>

#include "../layout.h"

// the law's templates in namespace fj::law (one bond, and whatever else includes these headers)
#define FJ_LAW_INLINE inline __attribute__((always_inline))
namespace fj::law {
#include "number.inl"
}  // namespace fj::law
