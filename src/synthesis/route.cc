#include "synthesis/route.h"

namespace sixbar::synthesis {
namespace {

// The Moebius reparametrizations that split the arc p(t) = p_t + tau(t) (p_g - p_t),
// tau(t) = gamma t / (1 + (gamma - 1) t), at t = c into two arcs of the same form: every Moebius map with
// f(0) = 0 and f(1) = 1 is tau for gamma = f'(0).
Complex tau(Complex gamma, double t) { return gamma * t / (1.0 + (gamma - 1.0) * t); }
Complex gamma_of_first_stretch(Complex gamma, double c) {
  const Complex d = 1.0 + (gamma - 1.0) * c;
  return (1.0 - c) * gamma / (d * d) / (1.0 - tau(gamma, c));
}
Complex gamma_of_final_stretch(Complex gamma, double c) { return c * gamma / tau(gamma, c); }

}  // namespace

Route synthesis_route(const GenericSet& set, const mechanism::Parameters& task, Complex gamma, double final_stretch) {
  const TrackingSpace space(set);
  const std::vector<Complex> start = space.coordinates(set.parameters);
  const std::vector<Complex> target = space.coordinates(task);
  const double c = final_stretch;
  std::vector<Complex> middle(target.size());
  for (std::size_t k = 0; k < target.size(); ++k) middle[k] = target[k] + tau(gamma, c) * (start[k] - target[k]);
  return {{start, middle, gamma_of_first_stretch(gamma, c)}, {middle, target, gamma_of_final_stretch(gamma, c)}};
}

}  // namespace sixbar::synthesis
