#pragma once
// A scalar function of t (s) given as an expression (muparser syntax: + - * / ^, sin cos tan
// exp log sqrt abs min max, pi, comparisons, && ||, c ? a : b). Derivatives by central
// differences (step 5 ms), as the paper does for the third derivative.
#include <memory>
#include <stdexcept>
#include <string>

#include "tss/trajectory/scalar_function.hpp"

namespace tss::trajectory {

class ExpressionError : public std::runtime_error {
 public:
  ExpressionError(const std::string& message, int position)
      : std::runtime_error(message), position_(position) {}
  int position() const { return position_; }  // 1-based character position, 0 if unknown

 private:
  int position_;
};

class ExpressionFunction final : public ScalarFunction {
 public:
  // Throws ExpressionError on a syntax error.
  explicit ExpressionFunction(const std::string& expression, double scale = 1.0);
  ~ExpressionFunction() override;
  Derivatives3 eval(double t) const override;
  double value(double t) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double scale_;
};

}  // namespace tss::trajectory
