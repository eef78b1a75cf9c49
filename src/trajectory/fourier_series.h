#pragma once
// A truncated real Fourier series of the crank angle, f(phi) = c + sum_{m=1..o} a_m cos(m phi) + b_m sin(m phi)
// (paper eq. 25, with Table 2's a0 row as the constant c itself: docs/equations.md §1).
#include <vector>

namespace sixbar::trajectory {

class FourierSeries {
 public:
  FourierSeries() = default;
  // a = {a_1 .. a_o}, b = {b_1 .. b_o}; both of the same size o, the order.
  FourierSeries(double constant, std::vector<double> a, std::vector<double> b);

  int order() const { return static_cast<int>(a_.size()); }
  double constant() const { return constant_; }
  const std::vector<double>& a() const { return a_; }  // cosine coefficients a_1 .. a_o
  const std::vector<double>& b() const { return b_; }  // sine coefficients b_1 .. b_o

  double value(double phi) const;
  double derivative(double phi) const;         // df/dphi
  double second_derivative(double phi) const;  // d^2f/dphi^2

 private:
  double constant_ = 0;
  std::vector<double> a_, b_;
};

}  // namespace sixbar::trajectory
