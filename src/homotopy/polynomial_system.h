#pragma once
// A System built from a parsed Bertini input file (issue 3, item 1a): F(x; p) and its Jacobians dF/dx
// and dF/dp compiled into straight-line programs (one per combination of requested outputs, so a call
// computes only what it asks for, in one pass). Evaluation is thread-safe and allocation-free after the
// first call on a thread (each thread keeps one scratch buffer, grown once).
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "homotopy/bertini_parser.h"
#include "homotopy/straight_line_program.h"
#include "homotopy/system.h"

namespace sixbar::homotopy {

class PolynomialSystem : public System {
 public:
  explicit PolynomialSystem(ParsedSystem parsed);
  static PolynomialSystem from_file(const std::filesystem::path& path);

  int num_variables() const override { return static_cast<int>(parsed_.variables.size()); }
  int num_parameters() const override { return static_cast<int>(parsed_.parameters.size()); }
  std::string name() const override { return parsed_.name; }
  // Exact total degree in the variables of each equation, for generic parameter values (expanded where
  // that stays under a size limit, else the structural bound); empty when the system is not polynomial.
  std::vector<int> degrees() const override { return degrees_; }

  void evaluate(const Complex* x, const Complex* p, Complex* f, Complex* jx, Complex* jp) const override;
  void evaluate(const ComplexDD* x, const ComplexDD* p, ComplexDD* f, ComplexDD* jx,
                ComplexDD* jp) const override;

  const ParsedSystem& parsed() const { return parsed_; }
  const std::vector<std::string>& variable_names() const { return parsed_.variables; }
  const std::vector<std::string>& parameter_names() const { return parsed_.parameters; }
  // False when an equation divides by an expression in the variables (no total-degree start then).
  bool is_polynomial() const { return !degrees_.empty(); }
  // The default parameter values of the file; nullopt when some parameter has none.
  std::optional<std::vector<Complex>> default_parameters() const;
  // Size of the program that computes f, plus jx and/or jp as asked.
  int num_instructions(bool with_jx, bool with_jp) const { return program(with_jx, with_jp).num_instructions(); }
  // Whether the programs were compiled from the expanded monomials (fewer instructions) rather than
  // from the expressions as written.
  bool uses_expanded_form() const { return expanded_form_; }
  // The expanded equations' terms, each as (exponents, log10 |coefficient|), for the scaling of
  // homotopy/scaling.h; empty when the system has parameters or is not expanded.
  using TermMagnitudes = std::vector<std::vector<std::pair<std::vector<int>, double>>>;
  const TermMagnitudes& term_magnitudes() const { return term_magnitudes_; }

 private:
  const StraightLineProgram& program(bool with_jx, bool with_jp) const {
    return programs_[(with_jx ? 1 : 0) + (with_jp ? 2 : 0)];
  }
  template <class S>
  void evaluate_impl(const S* x, const S* p, S* f, S* jx, S* jp) const;

  ParsedSystem parsed_;
  std::vector<int> degrees_;
  StraightLineProgram programs_[4];
  int max_registers_ = 0;
  bool expanded_form_ = false;
  TermMagnitudes term_magnitudes_;
};

}  // namespace sixbar::homotopy
