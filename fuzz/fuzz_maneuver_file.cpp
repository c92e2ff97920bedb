// libFuzzer harness: any byte string through maneuver parsing and validation. Bad input must
// end in io::InputError (exit 2 in the command); any other exception, a crash, a sanitizer
// report, a leak or a hang is a bug. Files a maneuver names (`trajectory.file`, `model.file`)
// resolve against fuzz/inputs, which holds a valid table and points at the shipped models.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tss/io/input_error.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/io/model_file.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  tss::io::set_data_directory(TSS_FUZZ_DATA_DIR);  // the shipped models of this source tree
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const tss::io::Maneuver m = tss::io::parse_maneuver(text, "fuzz.yaml", TSS_FUZZ_INPUTS_DIR);
    // What the command does next with a parsed maneuver, short of solving it.
    (void)m.trajectory->at(0.0);
    (void)m.trajectory->at(m.trajectory->duration_s());
  } catch (const tss::io::InputError&) {
    // The expected outcome for bad input.
  }
  return 0;
}
