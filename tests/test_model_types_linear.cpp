// The model-type battery (model_type_battery.hpp) on the linear-aero Bo-105 and the example's
// Bo-105 with first-order actuators, and what the actuators must leave unchanged.
#include "model_type_battery.hpp"

using LinearTypes = ::testing::Types<model::LinearAeroModel, LaggedBo105>;
INSTANTIATE_TYPED_TEST_SUITE_P(Linear, EveryModel, LinearTypes);

TEST(LaggedModel, TransmissionZerosAreTheBaseModelsZeros) {
  // A first-order actuator in front of every control adds poles and no zeros.
  const LaggedBo105 lagged = ModelTraits<LaggedBo105>::make();
  const model::TrimRequest level{.speed_mps = kSpeed60kt};
  for (auto extra : {core::ExtraCondition::kSideslip, core::ExtraCondition::kHeading}) {
    const auto a = analysis::analyze_trim(lagged, level, extra);
    const auto b = analysis::analyze_trim(lagged.aerodynamics(), level, extra);
    Poles za, zb;
    for (const auto& z : a.zeros) za.push_back(z.value);
    for (const auto& z : b.zeros) zb.push_back(z.value);
    EXPECT_TRUE(same_multiset(za, zb, 1e-4)) << text_of(za) << "\nbase " << text_of(zb);
  }
}
