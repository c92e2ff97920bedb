#include "tss/trajectory/expression_function.hpp"

#include <muParser.h>

#include <numbers>

namespace tss::trajectory {

struct ExpressionFunction::Impl {
  mutable double t = 0.0;
  mu::Parser parser;
};

ExpressionFunction::ExpressionFunction(const std::string& expression, double scale)
    : impl_(std::make_unique<Impl>()), scale_(scale) {
  try {
    impl_->parser.DefineConst("pi", std::numbers::pi);
    impl_->parser.DefineVar("t", &impl_->t);
    impl_->parser.SetExpr(expression);
    impl_->parser.Eval();  // muparser parses lazily: force the syntax check now
  } catch (const mu::Parser::exception_type& e) {
    throw ExpressionError(e.GetMsg(), static_cast<int>(e.GetPos()) + 1);
  }
}

ExpressionFunction::~ExpressionFunction() = default;

double ExpressionFunction::value(double t) const {
  impl_->t = t;
  return scale_ * impl_->parser.Eval();
}

Derivatives3 ExpressionFunction::eval(double t) const {
  constexpr double h = 5e-3;
  const double f0 = value(t), fp = value(t + h), fm = value(t - h);
  const double fp2 = value(t + 2 * h), fm2 = value(t - 2 * h);
  return {f0, (fp - fm) / (2 * h), (fp - 2 * f0 + fm) / (h * h),
          (fp2 - 2 * fp + 2 * fm - fm2) / (2 * h * h * h)};
}

}  // namespace tss::trajectory
