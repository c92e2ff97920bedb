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

// TSS_FUNCTION_MODEL_ENDS_ONLY (CMake's option of that name, which defines it for every user of
// the library): 12 and 16 alone. The sanitizer tree builds so: sizes 13-15 are the same code
// with another N, and compiling them took about an eighth of its build (docs/testing.md).
#ifdef TSS_FUNCTION_MODEL_ENDS_ONLY
#define TSS_FUNCTION_MODEL_SIZES(X) X(12) X(16)
#else
#define TSS_FUNCTION_MODEL_SIZES(X) X(12) X(13) X(14) X(15) X(16)
#endif

namespace tss::model {
// The compiled sizes, as TSS_FUNCTION_MODEL_SIZES lists them.
#define TSS_FUNCTION_MODEL_TYPE(N) , FunctionModel<N>
namespace detail {
template <typename Ignored, typename... Models>
using DropFirst = std::tuple<Models...>;
}  // namespace detail
using CompiledFunctionModels =
    detail::DropFirst<void TSS_FUNCTION_MODEL_SIZES(TSS_FUNCTION_MODEL_TYPE)>;
#undef TSS_FUNCTION_MODEL_TYPE
inline constexpr int kSmallestFunctionModelSize = 12;
inline constexpr int kLargestFunctionModelSize = 16;
// Whether size N is one of them (the Python package refuses the others by name).
template <int N>
inline constexpr bool kIsCompiledFunctionModelSize = false;
#define TSS_FUNCTION_MODEL_IS_COMPILED(N) \
  template <>                             \
  inline constexpr bool kIsCompiledFunctionModelSize<N> = true;
TSS_FUNCTION_MODEL_SIZES(TSS_FUNCTION_MODEL_IS_COMPILED)
#undef TSS_FUNCTION_MODEL_IS_COMPILED
}  // namespace tss::model

#ifndef TSS_NO_EXTERN_TEMPLATES
#define TSS_EXTERN_FUNCTION_MODEL(N)                          \
  TSS_SOLVERS_FOR_MODEL(extern, tss::model::FunctionModel<N>) \
  TSS_ANALYSIS_FOR_MODEL(extern, tss::model::FunctionModel<N>)
TSS_FUNCTION_MODEL_SIZES(TSS_EXTERN_FUNCTION_MODEL)
#undef TSS_EXTERN_FUNCTION_MODEL
#endif
