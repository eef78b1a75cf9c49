#include "candidates/motion_extent.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sixbar::candidates {

using mechanism::Complex;

void MotionExtent::AngleExtremes::add(Complex u, Complex v) {
  const Complex w = std::conj(u) * v;
  const double key = w.real() / (std::abs(w.imag()) + std::abs(w.real()));
  if (key > key_smallest) key_smallest = key, u_smallest = u, v_smallest = v;
  if (key < key_largest) key_largest = key, u_largest = u, v_largest = v;
}

void MotionExtent::AngleExtremes::into(double* min, double* max) const {
  auto angle = [](Complex u, Complex v) { return std::abs(std::arg(v / u)); };
  if (key_smallest > -2) *min = std::min(*min, angle(u_smallest, v_smallest));
  if (key_largest < 2) *max = std::max(*max, angle(u_largest, v_largest));
}

MotionExtent::MotionExtent() {
  footprint_.x_min = footprint_.y_min = 1e300;
  footprint_.x_max = footprint_.y_max = -1e300;
  for (Complex z : {mechanism::Linkage::A, mechanism::Linkage::B}) {
    footprint_.x_min = std::min(footprint_.x_min, z.real());
    footprint_.x_max = std::max(footprint_.x_max, z.real());
    footprint_.y_min = std::min(footprint_.y_min, z.imag());
    footprint_.y_max = std::max(footprint_.y_max, z.imag());
  }
}

void MotionExtent::add(const mechanism::Linkage& m) {
  at_G_.add(m.C - m.G, m.D - m.G);
  at_H_.add(m.C - m.H, m.F - m.H);
  for (Complex z : {m.C, m.D, m.F, m.G, m.H}) {
    footprint_.x_min = std::min(footprint_.x_min, z.real());
    footprint_.x_max = std::max(footprint_.x_max, z.real());
    footprint_.y_min = std::min(footprint_.y_min, z.imag());
    footprint_.y_max = std::max(footprint_.y_max, z.imag());
  }
}

mechanism::TransmissionAngles MotionExtent::transmission() const {
  mechanism::TransmissionAngles ta;
  ta.min_G = ta.min_H = std::numbers::pi;
  at_G_.into(&ta.min_G, &ta.max_G);
  at_H_.into(&ta.min_H, &ta.max_H);
  ta.min = std::min(ta.min_G, ta.min_H);
  ta.max = std::max(ta.max_G, ta.max_H);
  return ta;
}

}  // namespace sixbar::candidates
