#pragma once
// A polynomial expanded into monomials (a sparse map from exponent vectors to coefficients). Used where
// the symbolic structure is not enough: the exact total degree of each equation (cancellations such as
// (x+1)^2 - x^2 lower it) and writing a system for other solvers (PHCpack). Evaluation uses the
// straight-line program, which measured faster (docs/solve-system.md).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "homotopy/double_double.h"
#include "homotopy/expression.h"

namespace sixbar::homotopy {

using Monomial = std::vector<int>;  // exponent of each variable
using SparsePolynomial = std::map<Monomial, ComplexDD>;

// Expands `roots` in the variables with the parameters fixed to `parameters`. Coefficients that cancel
// to double-double rounding are dropped. Returns nullopt when a root divides by an expression in the
// variables or when more than `max_terms` terms appear in one intermediate polynomial.
std::optional<std::vector<SparsePolynomial>> expand(const ExpressionGraph& graph, const std::vector<int>& roots,
                                                    int num_variables, const std::vector<ComplexDD>& parameters,
                                                    std::size_t max_terms = 100000);
// The same with the num_parameters parameters kept symbolic: monomials have num_variables +
// num_parameters exponents (parameters last). Also nullopt when a root divides by a parameter expression.
std::optional<std::vector<SparsePolynomial>> expand_symbolic(const ExpressionGraph& graph,
                                                             const std::vector<int>& roots, int num_variables,
                                                             int num_parameters, std::size_t max_terms = 100000);

// Total degree in the first `num_variables` exponents (all when negative); -1 for the zero polynomial.
int total_degree(const SparsePolynomial& polynomial, int num_variables = -1);

// The expanded polynomials as sums of coefficient * monomial in a graph over the same variables and
// parameters (monomials in the layout of expand_symbolic). Returns the root of each.
std::vector<int> build_expanded(const std::vector<SparsePolynomial>& polynomials, int num_variables,
                                ExpressionGraph& graph);

// The polynomial in PHCpack's input syntax ("+ (1.5 + 2*i)*x1^2*x2 ...;") with variables named names[k].
std::string to_phc_text(const SparsePolynomial& polynomial, const std::vector<std::string>& names);

}  // namespace sixbar::homotopy
