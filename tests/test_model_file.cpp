// Model files: the shipped ones load; bad ones give an error naming file, line and field.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tss/io/input_error.hpp"
#include "tss/io/model_file.hpp"
#include "tss/io/model_registry.hpp"

using namespace tss;

namespace {

std::string shipped_text() {
  std::ifstream in(io::data_directory() + "/models/bo105.yaml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Parses and returns the error message ("" when it parsed).
std::string error_of(const std::string& text) {
  try {
    io::parse_model(text, "bad.yaml");
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    return e.what();
  }
  return "";
}

// The N of a message "bad.yaml:N: ...", or -1.
int line_of(const std::string& message) {
  const std::string prefix = "bad.yaml:";
  if (message.rfind(prefix, 0) != 0) return -1;
  const auto colon = message.find(':', prefix.size());
  if (colon == std::string::npos) return -1;
  return std::stoi(message.substr(prefix.size(), colon - prefix.size()));
}

}  // namespace

TEST(ModelFile, ShippedModelsLoad) {
  for (const auto& name : io::builtin_model_names()) {
    if (!io::load_builtin_source(name)
             .as<model::Helicopter>()) {  // configurations: tests/test_helisim_model.cpp
      EXPECT_THROW(io::load_builtin_model(name), io::InputError) << name;
      continue;
    }
    const auto heli = io::load_builtin_model(name);
    EXPECT_EQ(heli.conditions.size(), 8u) << name;
    EXPECT_GT(heli.mass.mass_kg, 1000.0) << name;
    std::string why;
    EXPECT_TRUE(heli.limits.is_valid(&why)) << why;
  }
}

TEST(ModelFile, MissingFieldIsNamed) {
  const std::string msg = error_of(replace_once(shipped_text(), "mass_kg: 2200.0\n", ""));
  EXPECT_NE(msg.find("missing required field 'mass_kg'"), std::string::npos) << msg;
  EXPECT_GT(line_of(msg), 0) << msg;
}

TEST(ModelFile, WrongMatrixSizeIsNamed) {
  // Drop the last column of the first B row.
  const std::string msg = error_of(replace_once(shipped_text(), "[3.6533, -8.4769, 3.3079, 0.0000]",
                                                "[3.6533, -8.4769, 3.3079]"));
  EXPECT_NE(msg.find("flight_conditions[1].B: row 1 must have 4 entries"), std::string::npos)
      << msg;
  const std::string rows = error_of(replace_once(
      shipped_text(),
      "      - [0.0607, 0.0088, 0.0656, 0.0000, -0.0173, -2.4296, 0.0000, -0.3185]\n", ""));
  EXPECT_NE(rows.find("flight_conditions[1].A: expected a 8x8 matrix"), std::string::npos) << rows;
}

TEST(ModelFile, NonNumericEntryIsNamedWithItsLine) {
  const std::string text = replace_once(shipped_text(), "[-0.0211, 0.0113,", "[-0.0211, abc,");
  const std::string msg = error_of(text);
  EXPECT_NE(msg.find("flight_conditions[1].A[1][2]: expected a number, got 'abc'"),
            std::string::npos)
      << msg;
  // The line is the one that holds the bad entry.
  std::istringstream lines(text);
  std::string line;
  int n = 0, expected = -1;
  while (std::getline(lines, line)) {
    ++n;
    if (line.find("abc") != std::string::npos) expected = n;
  }
  EXPECT_EQ(line_of(msg), expected) << msg;
}

TEST(ModelFile, InvertedControlLimitsAreNamed) {
  const std::string msg =
      error_of(replace_once(shipped_text(), "theta_0: [0.0, 24.0]", "theta_0: [24.0, 0.0]"));
  EXPECT_NE(msg.find("control_limits_deg.theta_0: min (24.0) must be below max (0.0)"),
            std::string::npos)
      << msg;
}

TEST(ModelFile, UnknownKeyAndSyntaxErrorAreReported) {
  const std::string unknown =
      error_of(replace_once(shipped_text(), "mass_kg:", "mass_lb: 1\nmass_kg:"));
  EXPECT_NE(unknown.find("unknown key 'mass_lb'"), std::string::npos) << unknown;
  const std::string syntax = error_of("name: [unclosed\nmass_kg: 1\n");
  EXPECT_NE(syntax.find("YAML syntax error"), std::string::npos) << syntax;
}

TEST(ModelFile, MissingFileIsReported) {
  try {
    io::load_model_file("/nonexistent/heli.yaml");
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "/nonexistent/heli.yaml:0: cannot read model file: No such file"),
              std::string::npos);
  }
}

TEST(ModelFile, UnknownBuiltinIsReported) {
  EXPECT_THROW(io::load_builtin_model("ah1g"), io::InputError);
}
