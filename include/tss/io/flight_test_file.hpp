#pragma once
// Reading published trim curves (data/sources/helisim-configuration.yaml, a helicopter's
// `trim_flight_test` block): each quantity on its own speed grid, as digitised.
#include <string>
#include <vector>

#include "tss/analysis/trim_comparison.hpp"

namespace tss::io {

// The curves of `helicopter` (e.g. "bo105"); throws io::InputError when the file has none.
std::vector<analysis::TrimCurve> load_trim_flight_test(const std::string& path,
                                                       const std::string& helicopter);

}  // namespace tss::io
