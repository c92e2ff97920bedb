// The two paths of test_paths.hpp, from the compile definitions tests/CMakeLists.txt gives this
// file alone.
#include "test_paths.hpp"

namespace tss_test {
const std::string& data_dir() {
  static const std::string dir = TSS_DATA;
  return dir;
}
const std::string& inverse_exe() {
  static const std::string exe = TSS_INVERSE_EXE;
  return exe;
}
}  // namespace tss_test
