#pragma once
// A number as messages print it (%g: "0.5", "1e+06").
#include <cstdio>
#include <string>

namespace tss::core {

inline std::string number_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace tss::core
