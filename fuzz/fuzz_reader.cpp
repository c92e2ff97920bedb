// libFuzzer harness over one of the project's other input readers, chosen when it is compiled
// (TSS_FUZZ_READER, fuzz/CMakeLists.txt): model files (the linear tables and the nonlinear
// Helisim files with their power section, both readers on every input), the MTE performance
// standard, response types, and the Level boundary charts. As for maneuvers
// (fuzz_maneuver_file.cpp): bad input must end in io::InputError; any other exception, a
// crash, a sanitizer report, a leak or a hang is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tss/io/helisim_file.hpp"
#include "tss/io/hq_levels_file.hpp"
#include "tss/io/input_error.hpp"
#include "tss/io/model_file.hpp"
#include "tss/io/mte_standard_file.hpp"
#include "tss/io/response_type_file.hpp"

#define TSS_FUZZ_MODEL 1
#define TSS_FUZZ_STANDARD 2
#define TSS_FUZZ_RESPONSE_TYPE 3
#define TSS_FUZZ_LEVEL_CHARTS 4

namespace {
template <typename Read>
void expect_located_errors(Read&& read) {
  try {
    read();
  } catch (const tss::io::InputError&) {
    // The expected outcome for bad input.
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
#if TSS_FUZZ_READER == TSS_FUZZ_MODEL
  expect_located_errors([&] { (void)tss::io::parse_model(text, "fuzz.yaml"); });
  expect_located_errors([&] { (void)tss::io::parse_helisim(text, "fuzz.yaml"); });
#elif TSS_FUZZ_READER == TSS_FUZZ_STANDARD
  expect_located_errors([&] { (void)tss::io::parse_mte_standard(text, "fuzz.yaml"); });
#elif TSS_FUZZ_READER == TSS_FUZZ_RESPONSE_TYPE
  expect_located_errors([&] { (void)tss::io::parse_response_type_section(text, "fuzz.yaml"); });
#elif TSS_FUZZ_READER == TSS_FUZZ_LEVEL_CHARTS
  expect_located_errors([&] { (void)tss::io::parse_level_charts(text, "fuzz.yaml"); });
#else
#error "TSS_FUZZ_READER: one of TSS_FUZZ_MODEL, _STANDARD, _RESPONSE_TYPE, _LEVEL_CHARTS"
#endif
  return 0;
}
