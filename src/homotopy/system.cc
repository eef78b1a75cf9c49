#include "homotopy/system.h"

#include <cstddef>
#include <vector>

namespace sixbar::homotopy {
namespace {

// dF/dp for the default directional derivative, per thread (evaluate must not allocate after warm-up and
// systems are shared by the tracker threads).
template <class S>
S* jp_scratch(std::size_t size) {
  thread_local std::vector<S> buffer;
  if (buffer.size() < size) buffer.resize(size);
  return buffer.data();
}

template <class S>
void directional_from_full(const System& system, const S* x, const S* p, const S* dp, S* f, S* jx, S* fdp) {
  if (!fdp) {
    system.evaluate(x, p, f, jx, nullptr);
    return;
  }
  const std::size_t n = static_cast<std::size_t>(system.num_variables());
  const std::size_t m = static_cast<std::size_t>(system.num_parameters());
  S* jp = jp_scratch<S>(n * m);
  system.evaluate(x, p, f, jx, jp);
  for (std::size_t i = 0; i < n; ++i) fdp[i] = S(0.0);
  for (std::size_t l = 0; l < m; ++l) {
    const S c = dp[l];
    const S* col = jp + n * l;
    for (std::size_t i = 0; i < n; ++i) fdp[i] += col[i] * c;
  }
}

}  // namespace

void System::evaluate_directional(const Complex* x, const Complex* p, const Complex* dp, Complex* f, Complex* jx,
                                  Complex* fdp) const {
  directional_from_full(*this, x, p, dp, f, jx, fdp);
}

void System::evaluate_directional(const ComplexDD* x, const ComplexDD* p, const ComplexDD* dp, ComplexDD* f,
                                  ComplexDD* jx, ComplexDD* fdp) const {
  directional_from_full(*this, x, p, dp, f, jx, fdp);
}

void System::evaluate_on_line(const ComplexLanes<4>* x, const Complex* a, const Complex* d,
                              const ComplexLanes<4>& tau, ComplexLanes<4>* f, ComplexLanes<4>* jx,
                              ComplexLanes<4>* fd) const {
  const std::size_t n = static_cast<std::size_t>(num_variables());
  const std::size_t m = static_cast<std::size_t>(num_parameters());
  Complex* scratch = jp_scratch<Complex>(m + n * (n + 3));
  Complex *p = scratch, *xl = p + m, *fl = xl + n, *fdl = fl + n, *jl = fdl + n;
  for (int lane = 0; lane < 4; ++lane) {
    const Complex s = tau.lane(lane);
    for (std::size_t l = 0; l < m; ++l) p[l] = a[l] + s * d[l];
    for (std::size_t k = 0; k < n; ++k) xl[k] = x[k].lane(lane);
    evaluate_directional(xl, p, d, fl, jx ? jl : nullptr, fd ? fdl : nullptr);
    for (std::size_t i = 0; i < n; ++i) {
      f[i].set_lane(lane, fl[i]);
      if (fd) fd[i].set_lane(lane, fdl[i]);
    }
    if (jx)
      for (std::size_t k = 0; k < n * n; ++k) jx[k].set_lane(lane, jl[k]);
  }
}

}  // namespace sixbar::homotopy
