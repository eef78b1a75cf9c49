#include "homotopy/straight_line_program.h"

#include <algorithm>

namespace sixbar::homotopy {
namespace {

// Plain complex products: std::complex's operator* calls the C99 NaN-recovering __muldc3 unless
// -ffast-math is on, which costs several times more than the four multiplies.
inline Complex mul(Complex a, Complex b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}
inline Complex div(Complex a, Complex b) {
  double d = b.real() * b.real() + b.imag() * b.imag();
  return {(a.real() * b.real() + a.imag() * b.imag()) / d, (a.imag() * b.real() - a.real() * b.imag()) / d};
}
inline ComplexDD mul(const ComplexDD& a, const ComplexDD& b) { return a * b; }
inline ComplexDD div(const ComplexDD& a, const ComplexDD& b) { return a / b; }

template <class S>
inline S power(S a, std::uint32_t n) {
  S r = a;
  --n;
  while (n > 0) {  // r = a^k so far; square-and-multiply over the remaining bits
    if (n & 1) r = mul(r, a);
    n >>= 1;
    if (n) a = mul(a, a);
  }
  return r;
}

}  // namespace

StraightLineProgram::StraightLineProgram(const ExpressionGraph& graph, int num_variables, int num_parameters,
                                         const std::vector<Output>& outputs)
    : num_variables_(num_variables), num_parameters_(num_parameters) {
  const NodeUses uses = node_uses(graph, outputs);
  std::vector<int> reg(graph.size(), -1);
  const int zero_reg = assign_input_registers(graph, uses, reg);
  const int first_temp = num_variables + num_parameters + static_cast<int>(constants_dd_.size());
  std::vector<Pending> pending = queue_operations(graph, uses, reg);
  schedule_by_level(pending, graph.size());
  allocate_registers(pending, outputs, first_temp, reg);
  for (const Output& o : outputs)
    outputs_.push_back({static_cast<std::uint32_t>(o.node >= 0 ? reg[o.node] : zero_reg),
                        static_cast<std::uint32_t>(o.segment), static_cast<std::uint32_t>(o.offset)});
}

StraightLineProgram::NodeUses StraightLineProgram::node_uses(const ExpressionGraph& graph,
                                                             const std::vector<Output>& outputs) {
  const int size = graph.size();
  NodeUses u{std::vector<int>(size, 0), std::vector<char>(size, 0), std::vector<char>(size, 0)};
  for (const Output& o : outputs)
    if (o.node >= 0) u.reachable[o.node] = u.is_output[o.node] = 1, ++u.uses[o.node];
  for (int id = size - 1; id >= 0; --id) {
    if (!u.reachable[id]) continue;
    const ExprNode& n = graph.node(id);
    if (n.a >= 0) u.reachable[n.a] = 1, ++u.uses[n.a];
    if (n.b >= 0 && n.kind != ExprKind::pow) u.reachable[n.b] = 1, ++u.uses[n.b];
  }
  return u;
}

int StraightLineProgram::assign_input_registers(const ExpressionGraph& graph, const NodeUses& uses,
                                                std::vector<int>& reg) {
  const int num_inputs = num_variables_ + num_parameters_;
  auto add_constant = [&](const ComplexDD& v) {
    constants_dd_.push_back(v);
    constants_d_.push_back(static_cast<Complex>(v));
    return num_inputs + static_cast<int>(constants_dd_.size()) - 1;
  };
  const int zero_reg = add_constant(ComplexDD(0.0));
  for (int id = 0; id < graph.size(); ++id) {
    if (!uses.reachable[id]) continue;
    const ExprNode& n = graph.node(id);
    if (n.kind == ExprKind::variable) reg[id] = n.index;
    if (n.kind == ExprKind::parameter) reg[id] = num_variables_ + n.index;
    if (n.kind == ExprKind::constant) reg[id] = add_constant(n.value);
  }
  return zero_reg;
}

std::vector<StraightLineProgram::Pending> StraightLineProgram::queue_operations(const ExpressionGraph& graph,
                                                                              const NodeUses& uses,
                                                                              const std::vector<int>& reg) {
  const int size = graph.size();
  std::vector<char> fused(size, 0);
  auto fusable = [&](int id) {
    return graph.node(id).kind == ExprKind::mul && uses.uses[id] == 1 && !uses.is_output[id];
  };
  std::vector<Pending> pending;
  for (int id = 0; id < size; ++id) {
    if (!uses.reachable[id] || reg[id] >= 0) continue;
    const ExprNode& n = graph.node(id);
    switch (n.kind) {
      case ExprKind::add:
        if (fusable(n.b)) {
          fused[n.b] = 1;
          pending.push_back({Op::mul_add, id, graph.node(n.b).a, graph.node(n.b).b, n.a});
        } else if (fusable(n.a)) {
          fused[n.a] = 1;
          pending.push_back({Op::mul_add, id, graph.node(n.a).a, graph.node(n.a).b, n.b});
        } else {
          pending.push_back({Op::add, id, n.a, n.b, -1});
        }
        break;
      case ExprKind::sub:
        if (fusable(n.b)) {
          fused[n.b] = 1;
          pending.push_back({Op::mul_sub, id, graph.node(n.b).a, graph.node(n.b).b, n.a});
        } else {
          pending.push_back({Op::sub, id, n.a, n.b, -1});
        }
        break;
      case ExprKind::mul: pending.push_back({Op::mul, id, n.a, n.b, -1}); break;
      case ExprKind::div: pending.push_back({Op::div, id, n.a, n.b, -1}); break;
      case ExprKind::neg: pending.push_back({Op::neg, id, n.a, -1, -1}); break;
      case ExprKind::pow: pending.push_back({Op::pow, id, n.a, n.exponent, -1}); break;
      default: break;
    }
  }
  // The fused products were queued before their consumers: drop them.
  pending.erase(std::remove_if(pending.begin(), pending.end(), [&](const Pending& p) { return fused[p.node]; }),
                pending.end());
  return pending;
}

void StraightLineProgram::schedule_by_level(std::vector<Pending>& pending, int size) {
  std::vector<int> level(size, 0);
  for (const Pending& p : pending) {
    int l = level[p.a];
    if (p.op != Op::pow && p.op != Op::neg) l = std::max(l, level[p.b]);
    if (p.c >= 0) l = std::max(l, level[p.c]);
    level[p.node] = l + 1;
  }
  std::stable_sort(pending.begin(), pending.end(), [&](const Pending& x, const Pending& y) {
    return level[x.node] != level[y.node] ? level[x.node] < level[y.node] : x.op < y.op;
  });
}

void StraightLineProgram::allocate_registers(const std::vector<Pending>& pending, const std::vector<Output>& outputs,
                                             int first_temp, std::vector<int>& reg) {
  // Liveness: a temporary dies after its last reader; outputs live to the end.
  const int count = static_cast<int>(pending.size());
  std::vector<int> last_use(reg.size(), -1);
  for (int i = 0; i < count; ++i) {
    const Pending& p = pending[i];
    last_use[p.a] = i;
    if (p.op != Op::pow && p.op != Op::neg) last_use[p.b] = i;
    if (p.c >= 0) last_use[p.c] = i;
  }
  for (const Output& o : outputs)
    if (o.node >= 0) last_use[o.node] = count;
  std::vector<int> free_regs;
  int next_reg = first_temp;
  code_.reserve(pending.size());
  for (int i = 0; i < count; ++i) {
    const Pending& p = pending[i];
    Instruction in{p.op, 0, static_cast<std::uint32_t>(reg[p.a]), 0, 0};
    in.b = p.op == Op::pow ? static_cast<std::uint32_t>(p.b)
           : p.op == Op::neg ? 0
                              : static_cast<std::uint32_t>(reg[p.b]);
    in.c = p.c >= 0 ? static_cast<std::uint32_t>(reg[p.c]) : 0;
    // Operands read for the last time free their registers first, so dst may reuse one (safe: every
    // operand is read before dst is written).
    int operands[3] = {p.a, (p.op == Op::pow || p.op == Op::neg) ? -1 : p.b, p.c};
    for (int k = 0; k < 3; ++k) {
      int o = operands[k];
      if (o < 0 || reg[o] < first_temp || last_use[o] != i) continue;
      if (std::find(free_regs.begin(), free_regs.end(), reg[o]) == free_regs.end()) free_regs.push_back(reg[o]);
    }
    int r;
    if (!free_regs.empty()) {
      r = free_regs.back();
      free_regs.pop_back();
    } else {
      r = next_reg++;
    }
    reg[p.node] = r;
    in.dst = static_cast<std::uint32_t>(r);
    if (runs_.empty() || code_[runs_.back().begin].op != in.op)
      runs_.push_back({static_cast<std::uint32_t>(code_.size()), 0});
    code_.push_back(in);
    runs_.back().end = static_cast<std::uint32_t>(code_.size());
  }
  num_registers_ = next_reg;
}

template <class S>
void StraightLineProgram::execute(const S* x, const S* p, S* const* segments, S* r,
                                  const std::vector<S>& constants) const {
  std::copy(x, x + num_variables_, r);
  std::copy(p, p + num_parameters_, r + num_variables_);
  std::copy(constants.begin(), constants.end(), r + num_variables_ + num_parameters_);
  const Instruction* code = code_.data();
  for (const Run& run : runs_) {
    const Instruction* first = code + run.begin;
    const Instruction* last = code + run.end;
    switch (first->op) {
      case Op::add:
        for (const Instruction* in = first; in != last; ++in) r[in->dst] = r[in->a] + r[in->b];
        break;
      case Op::sub:
        for (const Instruction* in = first; in != last; ++in) r[in->dst] = r[in->a] - r[in->b];
        break;
      case Op::mul:
        for (const Instruction* in = first; in != last; ++in) r[in->dst] = mul(r[in->a], r[in->b]);
        break;
      case Op::div:
        for (const Instruction* in = first; in != last; ++in) r[in->dst] = div(r[in->a], r[in->b]);
        break;
      case Op::neg:
        for (const Instruction* in = first; in != last; ++in) r[in->dst] = -r[in->a];
        break;
      case Op::pow:
        for (const Instruction* in = first; in != last; ++in) r[in->dst] = power(r[in->a], in->b);
        break;
      case Op::mul_add:
        for (const Instruction* in = first; in != last; ++in) r[in->dst] = mul(r[in->a], r[in->b]) + r[in->c];
        break;
      case Op::mul_sub:
        for (const Instruction* in = first; in != last; ++in) r[in->dst] = r[in->c] - mul(r[in->a], r[in->b]);
        break;
    }
  }
  for (const OutputSlot& o : outputs_) segments[o.segment][o.offset] = r[o.reg];
}

void StraightLineProgram::run(const Complex* x, const Complex* p, Complex* const* segments,
                              Complex* scratch) const {
  execute(x, p, segments, scratch, constants_d_);
}

void StraightLineProgram::run(const ComplexDD* x, const ComplexDD* p, ComplexDD* const* segments,
                              ComplexDD* scratch) const {
  execute(x, p, segments, scratch, constants_dd_);
}

}  // namespace sixbar::homotopy
