#include "trajectory/fourier_series.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace sixbar::trajectory {

FourierSeries::FourierSeries(double constant, std::vector<double> a, std::vector<double> b)
    : constant_(constant), a_(std::move(a)), b_(std::move(b)) {
  if (a_.size() != b_.size()) throw std::invalid_argument("FourierSeries: a and b differ in size");
}

double FourierSeries::value(double phi) const {
  double f = constant_;
  for (std::size_t i = 0; i < a_.size(); ++i) {
    const double m = static_cast<double>(i + 1);
    f += a_[i] * std::cos(m * phi) + b_[i] * std::sin(m * phi);  // paper eq. 25
  }
  return f;
}

double FourierSeries::derivative(double phi) const {
  double f = 0;
  for (std::size_t i = 0; i < a_.size(); ++i) {
    const double m = static_cast<double>(i + 1);
    f += m * (-a_[i] * std::sin(m * phi) + b_[i] * std::cos(m * phi));
  }
  return f;
}

double FourierSeries::second_derivative(double phi) const {
  double f = 0;
  for (std::size_t i = 0; i < a_.size(); ++i) {
    const double m = static_cast<double>(i + 1);
    f -= m * m * (a_[i] * std::cos(m * phi) + b_[i] * std::sin(m * phi));
  }
  return f;
}

}  // namespace sixbar::trajectory
