#pragma once
// The macro that compiles (or declares compiled, with `extern`) trim, linearisation, the trim
// analysis, the constant-control simulation and the plain derivative call for one model type; used beside each model as
// TSS_SOLVERS_FOR_MODEL is (include/tss/models/*/compiled.hpp). Nothing here names a model.
#include "tss/analysis/linear_analysis.hpp"
#include "tss/model/derivative_at.hpp"
#include "tss/model/linearize.hpp"
#include "tss/model/trim.hpp"
#include "tss/sim/forward_simulation.hpp"

// The functions for one model type at namespace scope; `extern` or nothing.
#define TSS_ANALYSIS_FOR_MODEL(EXTERN, MODEL)                                                    \
  EXTERN template tss::model::BasicTrimResult<MODEL::kStateSize> tss::model::trim(               \
      const MODEL&, const tss::model::TrimRequest&,                                              \
      const tss::model::TrimGuess<MODEL::kStateSize>&, const tss::model::TrimOptions&);          \
  EXTERN template tss::model::BasicTrimResult<MODEL::kStateSize> tss::model::trim(               \
      const MODEL&, const tss::model::TrimRequest&, const tss::model::TrimOptions&);             \
  EXTERN template tss::model::BasicLinearization<MODEL::kStateSize> tss::model::linearize(       \
      const MODEL&, const tss::model::StateOf<MODEL>&, const tss::core::Control&, double,        \
      const tss::env::LocalAir*);                                                                \
  EXTERN template tss::analysis::TrimAnalysis tss::analysis::analyze_trim(                       \
      const MODEL&, const tss::model::TrimRequest&, tss::core::ExtraCondition);                  \
  EXTERN template tss::sim::Trajectory tss::sim::simulate(                                       \
      const MODEL&, const tss::model::StateOf<MODEL>&, const tss::sim::ConstantControl&, double, \
      double, const tss::sim::SimulationOptions&);                                               \
  EXTERN template tss::model::StateOf<MODEL> tss::model::derivative_at(                          \
      const MODEL&, const tss::model::StateOf<MODEL>&, const tss::core::Control&,                \
      const tss::env::LocalAir*);
