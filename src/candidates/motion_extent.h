#pragma once
// The transmission angles and the footprint of a linkage over a sequence of its configurations (the
// samples of its working branch), computed as mechanism::analyze_function_generator computes them
// (docs/mechanism.md), so that a cognate's can be taken along the branch of the member that was traced.
#include "mechanism/function_analysis.h"
#include "mechanism/linkage.h"

namespace sixbar::candidates {

class MotionExtent {
 public:
  MotionExtent();
  void add(const mechanism::Linkage& moved);  // the joints in one configuration
  mechanism::TransmissionAngles transmission() const;
  const mechanism::Footprint& footprint() const { return footprint_; }

 private:
  // The samples of least and greatest angle between u and v by a key that decreases with the angle on
  // [0, pi] (cos / (|sin| + |cos|)); the angles themselves are taken at those two only.
  struct AngleExtremes {
    double key_smallest = -2, key_largest = 2;
    mechanism::Complex u_smallest, v_smallest, u_largest, v_largest;
    void add(mechanism::Complex u, mechanism::Complex v);
    void into(double* min, double* max) const;
  };
  AngleExtremes at_G_, at_H_;
  mechanism::Footprint footprint_;
};

}  // namespace sixbar::candidates
