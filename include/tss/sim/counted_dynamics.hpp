#pragma once
// The model's derivative function with a call counter. Every solver and integrator calls the
// model through this, so 'rhs_evaluations' means the same thing for every method.
#include <cstdint>

#include "tss/core/state.hpp"
#include "tss/model/model_concept.hpp"

namespace tss::sim {

template <model::RotorcraftModel Model>
class CountedDynamics {
 public:
  using State = model::StateOf<Model>;

  explicit CountedDynamics(const Model& model) : model_(&model) {}

  State operator()(const State& x, const core::Control& u) {
    ++evaluations_;
    return model_->derivative(x, u);
  }
  const Model& model() const { return *model_; }
  std::uint64_t evaluations() const { return evaluations_; }
  void reset_count() { evaluations_ = 0; }

 private:
  const Model* model_;
  std::uint64_t evaluations_ = 0;
};

}  // namespace tss::sim
