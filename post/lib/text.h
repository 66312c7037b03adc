// Numbers as text: the one formatter of the tools' tables, logs, keys and messages.
#pragma once

#include <cstdio>
#include <string>

namespace fj::post {

// printf's %.<digits>g ("inf", "-inf", "nan" as printf writes them).
inline std::string number_text(double v, int digits = 6) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

}  // namespace fj::post
