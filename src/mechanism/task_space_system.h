#pragma once
// The Stephenson II system in coordinates adapted to the task space. A real task has Qb_j = conj(Q_j) =
// 1/Q_j and Sb_j = 1/S_j (unit rotations); the complexification of the real tasks is the 20-dimensional
// task space Q_j Qb_j = S_j Sb_j = 1 of the 40-dimensional parameter space of SynthesisSystem. This system
// has the 40 parameters w = [u, e], u = [Q_1..Q_10, S_1..S_10] and e = [eQ_1..eQ_10, eS_1..eS_10], and
// evaluates SynthesisSystem at p = [u, (1 + e) / u]: the task space is e = 0, so a straight-line parameter
// homotopy between two of its points never leaves it, and the generic set at a random complex point of
// it (every isolated nonsingular solution there) reaches every real task with one path per finite
// solution a real task can have (synthesis/task_space_set.h).
//
// Why e and not 1/u alone: a real task as rounded to double has conj(Q) != 1/Q in the last bit, and at the
// condition numbers of real tasks (1e12) that moves a solution by 1e-5 and breaks xb = conj(x). Its
// coordinate e = conj(Q) Q - 1 = |Q|^2 - 1 (about 1e-16) is exact in double-double, and so is
// (1 + e) / Q = conj(Q) there: the homotopy ends at the task itself.
#include <string>
#include <vector>

#include "mechanism/synthesis_system.h"

namespace sixbar::mechanism {

inline constexpr int kTaskSpaceDimension = 2 * kPositions;  // u; e = 0 on the task space

// w = [u, p_b u - 1] of a point p (40 SynthesisSystem parameters, u = p's first 20 nonzero), the
// products in double-double; and back, p = [u, (1 + e) / u].
std::vector<Complex> task_space_coordinates(const std::vector<Complex>& p);
std::vector<Complex> from_task_space_coordinates(const std::vector<Complex>& w);
// The point of the task space with these 20 u coordinates (e = 0): p = [u, 1/u].
std::vector<Complex> embed_task_space(const Complex* u);
// |p_b u - 1| <= tolerance in every coordinate (40 parameters).
bool on_task_space(const std::vector<Complex>& p, double tolerance = 1e-12);

class TaskSpaceSystem final : public homotopy::System {
 public:
  int num_variables() const override { return kNumUnknowns; }
  int num_parameters() const override { return kNumParameters; }
  std::string name() const override { return "stephenson2_eliminated_task_space"; }
  std::vector<int> degrees() const override { return std::vector<int>(kNumUnknowns, 8); }

  // jp by the chain rule: dF/du_k = dF/dp_k - dF/dpb_k pb_k / u_k, dF/de_k = dF/dpb_k / u_k.
  void evaluate(const Complex* x, const Complex* w, Complex* f, Complex* jx, Complex* jp) const override;
  void evaluate(const homotopy::ComplexDD* x, const homotopy::ComplexDD* w, homotopy::ComplexDD* f,
                homotopy::ComplexDD* jx, homotopy::ComplexDD* jp) const override;
  // The direction dw = [du, de] is carried to dp = [du, de / u - pb du / u], SynthesisSystem contracts it.
  void evaluate_directional(const Complex* x, const Complex* w, const Complex* dw, Complex* f, Complex* jx,
                            Complex* fdp) const override;
  void evaluate_directional(const homotopy::ComplexDD* x, const homotopy::ComplexDD* w,
                            const homotopy::ComplexDD* dw, homotopy::ComplexDD* f, homotopy::ComplexDD* jx,
                            homotopy::ComplexDD* fdp) const override;
  // Four points on a line of w at once, in PairLanes (mechanism/stephenson_lanes.h).
  bool has_line_lanes() const override { return true; }
  void evaluate_on_line(const homotopy::ComplexLanes<4>* x, const Complex* a, const Complex* d,
                        const homotopy::ComplexLanes<4>& tau, homotopy::ComplexLanes<4>* f,
                        homotopy::ComplexLanes<4>* jx, homotopy::ComplexLanes<4>* fd) const override;

 private:
  template <class S>
  void evaluate_impl(const S* x, const S* w, S* f, S* jx, S* jp) const;

  SynthesisSystem full_;
};

}  // namespace sixbar::mechanism
