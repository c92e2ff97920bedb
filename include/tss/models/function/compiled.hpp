#pragma once
// The function model (function_model.hpp) in every size it is compiled for, with its solvers
// and analysis already compiled into tss_inverse::models (src/models/function/*.cpp): the 12
// rigid-body states and up to four of the model's own (inflow, rotor speed, flapping, ...).
// A size outside the list is refused by the layers that build the model (the Python package
// says which sizes exist); a C++ user may instantiate any size from the generic headers.
#include <tuple>

#include "tss/analysis/instantiate.hpp"
#include "tss/inverse/instantiate.hpp"
#include "tss/models/function/function_model.hpp"

namespace tss::model {
// The compiled sizes; TSS_FUNCTION_MODEL_SIZES below lists the same numbers for the macros.
using CompiledFunctionModels = std::tuple<FunctionModel<12>, FunctionModel<13>, FunctionModel<14>,
                                          FunctionModel<15>, FunctionModel<16>>;
inline constexpr int kSmallestFunctionModelSize = 12;
inline constexpr int kLargestFunctionModelSize = 16;
}  // namespace tss::model

#define TSS_FUNCTION_MODEL_SIZES(X) X(12) X(13) X(14) X(15) X(16)

#ifndef TSS_NO_EXTERN_TEMPLATES
#define TSS_EXTERN_FUNCTION_MODEL(N)                          \
  TSS_SOLVERS_FOR_MODEL(extern, tss::model::FunctionModel<N>) \
  TSS_ANALYSIS_FOR_MODEL(extern, tss::model::FunctionModel<N>)
TSS_FUNCTION_MODEL_SIZES(TSS_EXTERN_FUNCTION_MODEL)
#undef TSS_EXTERN_FUNCTION_MODEL
#endif
