#pragma once
// A new NumPy array holding a copy of an Eigen vector (the Python side may keep or change it).
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <cstddef>

namespace tss::python {

template <typename Vector>
nanobind::object numpy_copy(const Vector& v) {
  auto* data = new double[static_cast<std::size_t>(v.size())];
  for (int i = 0; i < v.size(); ++i) data[i] = v(i);
  nanobind::capsule owner(data, [](void* p) noexcept { delete[] static_cast<double*>(p); });
  return nanobind::cast(nanobind::ndarray<nanobind::numpy, double, nanobind::ndim<1>>(
      data, {static_cast<std::size_t>(v.size())}, owner));
}

}  // namespace tss::python
