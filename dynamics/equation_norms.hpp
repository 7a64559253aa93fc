#pragma once
/// \file
/// \brief The residual norms of one step, one per conservation equation, held in place: a
///        step returns them without allocating (the time loop allocates nothing,
///        tests/dynamics/test_no_allocation.cpp).

#include <array>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace redyn::dynamics {

/// \brief L2 norms per equation: Dim + 2 of them (4 in 2-D, 5 in 3-D), or none before the
///        first step. A fixed-capacity sequence with the reading part of std::vector's interface.
class EquationNorms {
 public:
  static constexpr std::size_t capacity = 5;

  EquationNorms() = default;
  /// \brief `count` norms, all zero. Throws std::invalid_argument above `capacity`.
  explicit EquationNorms(std::size_t count) : m_count(count) {
    if (count > capacity) {
      throw std::invalid_argument("EquationNorms: more equations than the 5 of 3-D Euler");
    }
  }

  std::size_t size() const { return m_count; }
  bool empty() const { return m_count == 0; }
  double& operator[](std::size_t k) { return m_values[k]; }
  double operator[](std::size_t k) const { return m_values[k]; }
  double* begin() { return m_values.data(); }
  double* end() { return m_values.data() + m_count; }
  const double* begin() const { return m_values.data(); }
  const double* end() const { return m_values.data() + m_count; }
  /// \brief A copy for the outputs (history rows), outside the step.
  std::vector<double> to_vector() const { return {begin(), end()}; }

 private:
  std::array<double, capacity> m_values{};
  std::size_t m_count = 0;
};

}  // namespace redyn::dynamics
