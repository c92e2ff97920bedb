#pragma once
// Shared test helpers: the shipped helicopters, loaded once per process.
#include <map>
#include <string>

#include "tss/core/units.hpp"
#include "tss/io/model_file.hpp"
#include "tss/models/compiled_models.hpp"  // trim and analysis compiled once
#include "tss/trajectory/maneuvers.hpp"

namespace tss::test {

inline const model::Helicopter& helicopter(const std::string& name) {
  static std::map<std::string, model::Helicopter> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, io::load_builtin_model(name)).first;
  return it->second;
}

inline const char* const kHelicopters[] = {"bo105", "lynx", "puma"};

// The linear-aero Bo-105 about 60 kt, the paper's stand-in for its AH-1G.
inline model::LinearAeroModel bo105_60kt() {
  return model::make_model(helicopter("bo105"), core::knots_to_mps(60.0));
}

// The paper's hurdle-hop (trajectory::HurdleHop's defaults), built once per process.
inline const trajectory::DesiredTrajectory& paper_hurdle_hop() {
  static const auto hop = trajectory::make_trajectory(trajectory::HurdleHop{});
  return *hop;
}

}  // namespace tss::test

#include "tss/io/model_registry.hpp"

namespace tss::test {

// The shipped nonlinear configurations (bo105_nonlinear, ...), loaded once per process.
inline const model::helisim::Configuration& configuration(const std::string& name) {
  static std::map<std::string, model::helisim::Configuration> cache;
  auto it = cache.find(name);
  if (it == cache.end())
    it = cache.emplace(name, io::load_builtin_helisim(name).configuration).first;
  return it->second;
}

inline const char* const kNonlinearHelicopters[] = {"bo105_nonlinear", "lynx_nonlinear",
                                                    "puma_nonlinear"};

}  // namespace tss::test
