#pragma once
// A straight-line program: the nodes of an ExpressionGraph that some outputs need, flattened into a list
// of register instructions (docs/equations.md §7, "Evaluation"). Registers hold the inputs (variables, then
// parameters), the constants, and temporaries reused once dead, so the scratch stays small. One program
// evaluates F and its Jacobians together, sharing every common subexpression. run() never allocates;
// the caller supplies scratch of num_registers() scalars (one per thread).
#include <cstdint>
#include <vector>

#include "homotopy/double_double.h"
#include "homotopy/expression.h"
#include "homotopy/system.h"

namespace sixbar::homotopy {

class StraightLineProgram {
 public:
  // One output: the value of `node` (-1 for an identically zero output) goes to segments[segment][offset].
  struct Output {
    int node = -1;
    int segment = 0;
    int offset = 0;
  };

  StraightLineProgram() = default;
  // Inputs are the graph's variables 0..num_variables-1 and parameters 0..num_parameters-1.
  StraightLineProgram(const ExpressionGraph& graph, int num_variables, int num_parameters,
                      const std::vector<Output>& outputs);

  int num_registers() const { return num_registers_; }
  int num_instructions() const { return static_cast<int>(code_.size()); }
  int num_runs() const { return static_cast<int>(runs_.size()); }

  // x: num_variables values, p: num_parameters values; segments[s] receives the outputs of segment s.
  // scratch must hold num_registers() values. Thread-safe for distinct scratch; allocation-free.
  void run(const Complex* x, const Complex* p, Complex* const* segments, Complex* scratch) const;
  void run(const ComplexDD* x, const ComplexDD* p, ComplexDD* const* segments, ComplexDD* scratch) const;

 private:
  enum class Op : std::uint8_t { add, sub, mul, div, neg, pow, mul_add, mul_sub };
  struct Instruction {
    Op op;
    std::uint32_t dst, a, b, c;  // pow: b is the exponent; mul_add: a*b + c; mul_sub: c - a*b
  };
  struct Run {
    std::uint32_t begin, end;  // code_[begin, end) share one operation
  };
  struct OutputSlot {
    std::uint32_t reg;
    std::uint32_t segment, offset;
  };
  template <class S>
  void execute(const S* x, const S* p, S* const* segments, S* r, const std::vector<S>& constants) const;

  // Building the program, in order. The graph's nodes that the outputs reach, how often each is read, and
  // which are outputs.
  struct NodeUses {
    std::vector<int> uses;
    std::vector<char> reachable, is_output;
  };
  // An operation before its registers are given (node ids; b: the exponent for pow).
  struct Pending {
    Op op;
    int node, a, b, c;
  };
  static NodeUses node_uses(const ExpressionGraph& graph, const std::vector<Output>& outputs);
  // Registers for inputs and constants (into reg, by node); returns the register of the constant zero,
  // always there for zero outputs.
  int assign_input_registers(const ExpressionGraph& graph, const NodeUses& uses, std::vector<int>& reg);
  // The operations of the other reachable nodes; a product used once, by a sum or difference, fuses into
  // it: a*b + c and c - a*b.
  static std::vector<Pending> queue_operations(const ExpressionGraph& graph, const NodeUses& uses,
                                               const std::vector<int>& reg);
  // By dependency level, and by operation within a level, so the program is a sequence of runs of one
  // operation each: the dispatch branch is taken once per run instead of once per instruction (a
  // mispredicted branch per instruction measured as most of the cost of the unscheduled program).
  static void schedule_by_level(std::vector<Pending>& pending, int size);
  // Temporaries from first_temp on, each reused once its last reader has run; code_, runs_ and
  // num_registers_ from them.
  void allocate_registers(const std::vector<Pending>& pending, const std::vector<Output>& outputs, int first_temp,
                          std::vector<int>& reg);

  int num_variables_ = 0, num_parameters_ = 0, num_registers_ = 0;
  std::vector<Instruction> code_;
  std::vector<Run> runs_;
  std::vector<Complex> constants_d_;      // copied to registers [n+m, n+m+c) before each run
  std::vector<ComplexDD> constants_dd_;
  std::vector<OutputSlot> outputs_;
};

}  // namespace sixbar::homotopy
