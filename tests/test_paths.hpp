#pragma once
// Where the tests find the shipped data and the tss_inverse command. The paths are compiled
// into one small file (test_paths.cpp) rather than into every test that uses them, so that a
// second clone of the repository (another absolute path) recompiles only that file: the other
// test files stay byte-identical for ccache (docs/testing.md).
#include <string>

namespace tss_test {
// The source tree's data/ directory (absolute).
const std::string& data_dir();
// The built tss_inverse command (absolute).
const std::string& inverse_exe();
}  // namespace tss_test
