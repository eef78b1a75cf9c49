#pragma once
// The straight-line parameter homotopy with the gamma trick (Morgan & Sommese's coefficient-parameter
// continuation, 1989; docs/equations.md §7): H(x, t) = F(x; p(t)), p(t) = p_target + tau(t) (p_start - p_target),
// tau(t) = gamma t / (1 + (gamma - 1) t). tau(1) = 1, tau(0) = 0, and for a generic complex gamma the real
// segment t in (0, 1] maps to a complex detour that misses the discriminant of F.
#include <functional>
#include <memory>
#include <vector>

#include "homotopy/homotopy.h"
#include "homotopy/system.h"

namespace sixbar::homotopy {

class ParameterHomotopy : public Homotopy {
 public:
  // Throws std::invalid_argument when a parameter vector does not have system.num_parameters() entries or
  // holds a NaN or an infinity, or when gamma is zero or not finite. The system must outlive this object.
  ParameterHomotopy(const System& system, std::vector<Complex> p_start, std::vector<Complex> p_target,
                    Complex gamma);

  // Re-targets without reallocation (monodromy loops, many tasks from one generic set); each pointer
  // addresses num_parameters() values. No validation: the caller checks its numbers.
  void set_parameters(const Complex* p_start, const Complex* p_target, Complex gamma);

  // A structured linear solve for the system's Jacobian dF/dx (which is dH/dx here); empty = dense LU.
  using SolverFactory = std::function<std::unique_ptr<LinearSolver>(int n)>;
  using SolverFactoryDD = std::function<std::unique_ptr<LinearSolverDD>(int n)>;
  void set_linear_solver_factory(SolverFactory factory, SolverFactoryDD factory_dd);

  int num_variables() const override { return n_; }
  void evaluate(const Complex* x, Complex t, Complex* h, Complex* hx, Complex* ht) const override;
  void evaluate(const ComplexDD* x, ComplexDD t, ComplexDD* h, ComplexDD* hx, ComplexDD* ht) const override;
  // p(t) of each lane on the system's line p_target + tau (p_start - p_target) (System::evaluate_on_line).
  bool has_lanes() const override { return system_.has_line_lanes(); }
  void evaluate_lanes(const ComplexLanes<4>* x, const ComplexLanes<4>& t, ComplexLanes<4>* h, ComplexLanes<4>* hx,
                      ComplexLanes<4>* ht) const override;
  std::unique_ptr<LinearSolver> make_linear_solver() const override;
  std::unique_ptr<LinearSolverDD> make_linear_solver_dd() const override;

  const System& system() const { return system_; }
  const std::vector<Complex>& p_start() const { return p_start_; }
  const std::vector<Complex>& p_target() const { return p_target_; }
  Complex gamma() const { return gamma_; }

 private:
  template <class S>
  void evaluate_impl(const S* x, S t, S* h, S* hx, S* ht) const;

  const System& system_;
  int n_, m_;
  std::vector<Complex> p_start_, p_target_;
  std::vector<Complex> dp_;                 // p_start - p_target
  std::vector<ComplexDD> p_target_dd_, dp_dd_;
  Complex gamma_;
  SolverFactory factory_;
  SolverFactoryDD factory_dd_;
};

}  // namespace sixbar::homotopy
