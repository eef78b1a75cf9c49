#pragma once
// An expression DAG over complex numbers: the common form of user systems (parsed Bertini input), their
// symbolic derivatives and the straight-line programs compiled from them. Nodes are hash-consed (equal
// subexpressions are one node) and simplified as they are built (constants folded, x*1, x+0, x^1 ...),
// so children always precede their parents and a node's index is a topological order.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "homotopy/double_double.h"

namespace sixbar::homotopy {

enum class ExprKind : std::uint8_t { constant, variable, parameter, add, sub, mul, div, neg, pow };

struct ExprNode {
  ExprKind kind = ExprKind::constant;
  int a = -1, b = -1;  // operands (b unused for neg and pow)
  int index = -1;      // variable or parameter index
  int exponent = 0;    // pow: integer exponent >= 2
  ComplexDD value;     // constant: its value, kept in double-double so DD evaluation is exact to DD
};

class ExpressionGraph {
 public:
  int constant(const ComplexDD& value);
  int variable(int index);
  int parameter(int index);
  int add(int a, int b);
  int sub(int a, int b);
  int mul(int a, int b);
  // Returns -1 when b is the constant zero (the caller reports the division by zero).
  int div(int a, int b);
  int neg(int a);
  // Any integer exponent; negative ones become 1 / a^|n|. Returns -1 for 0^negative.
  int pow(int a, int exponent);

  const ExprNode& node(int id) const { return nodes_[id]; }
  int size() const { return static_cast<int>(nodes_.size()); }
  bool is_constant(int id) const { return nodes_[id].kind == ExprKind::constant; }
  bool is_constant_value(int id, double value) const;

  // Total degree in the variables of node `id`, an upper bound from the structure (sum for *, max for +);
  // -1 when the node divides by an expression in the variables (not a polynomial).
  int structural_degree(int id) const;
  // Whether the node depends on any variable / any parameter.
  bool depends_on_variables(int id) const { return flags_[id] & kVariableFlag; }
  bool depends_on_parameters(int id) const { return flags_[id] & kParameterFlag; }

  // Partial derivatives of each root with respect to the independents (variables 0..n-1, then
  // parameters n..n+m-1): result[r][j] is a node id, or -1 for an identically zero derivative.
  // Derivative nodes are added to this graph (forward mode over the DAG, structural zeros skipped).
  std::vector<std::vector<int>> differentiate(const std::vector<int>& roots, int num_variables,
                                              int num_parameters);

 private:
  static constexpr std::uint8_t kVariableFlag = 1, kParameterFlag = 2;
  struct Key {
    ExprKind kind;
    int a, b, index, exponent;
    double re_hi, re_lo, im_hi, im_lo;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };
  int intern(const ExprNode& n);

  std::vector<ExprNode> nodes_;
  std::vector<std::uint8_t> flags_;
  std::vector<int> degree_;
  std::unordered_map<Key, int, KeyHash> index_;
};

}  // namespace sixbar::homotopy
