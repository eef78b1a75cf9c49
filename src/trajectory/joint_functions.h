#pragma once
// The four joint functions psi_A = f_A(phi) .. psi_D = f_D(phi) of the TRR chain (paper eq. 26, Table 2).
#include <utility>

#include "trajectory/fourier_series.h"

namespace sixbar::trajectory {

enum class Joint { A, B, C, D };

inline constexpr Joint kJoints[] = {Joint::A, Joint::B, Joint::C, Joint::D};

inline char joint_letter(Joint j) { return static_cast<char>('A' + static_cast<int>(j)); }

struct JointFunctions {
  FourierSeries psi_A, psi_B, psi_C, psi_D;

  const FourierSeries& operator[](Joint j) const {
    switch (j) {
      case Joint::A: return psi_A;
      case Joint::B: return psi_B;
      case Joint::C: return psi_C;
      case Joint::D: break;
    }
    return psi_D;
  }
  FourierSeries& operator[](Joint j) { return const_cast<FourierSeries&>(std::as_const(*this)[j]); }
};

}  // namespace sixbar::trajectory
