// The model-type battery (model_type_battery.hpp) on the nonlinear Bo-105, with quasi-static
// and with dynamic inflow.
#include "model_type_battery.hpp"

using NonlinearTypes = ::testing::Types<io::NonlinearModel, io::NonlinearDynamicInflowModel>;
INSTANTIATE_TYPED_TEST_SUITE_P(Nonlinear, EveryModel, NonlinearTypes);
