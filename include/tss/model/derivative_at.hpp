#pragma once
// x_dot = f(x, u) of any model, in the given steady air or (nullptr) the model's own calm air.
// Compiled once for each shipped model (TSS_ANALYSIS_FOR_MODEL, tss/analysis/instantiate.hpp),
// so that a loop over any model (the HQ sweep) calls it rather than compiling the model's
// derivative into itself again: it is deliberately not inline.
#include "tss/model/environment_support.hpp"
#include "tss/model/model_concept.hpp"

namespace tss::model {

template <RotorcraftModel M>
StateOf<M> derivative_at(const M& model, const StateOf<M>& x, const core::Control& u,
                         const env::LocalAir* air);

template <RotorcraftModel M>
StateOf<M> derivative_at(const M& model, const StateOf<M>& x, const core::Control& u,
                         const env::LocalAir* air) {
  return air ? derivative_in_air(model, x, u, *air) : StateOf<M>(model.derivative(x, u));
}

}  // namespace tss::model
