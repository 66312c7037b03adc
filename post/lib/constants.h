// Constants shared by post/, tools/ and src/pack (one definition each).
#pragma once

namespace fj {

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace fj
