#include "mechanism/task_space_system.h"

#include <random>

#include <gtest/gtest.h>

#include "homotopy/scalar.h"
#include "support/planting.h"
#include "mechanism/task_positions.h"
#include "test_support.h"

namespace sixbar::mechanism {
namespace {

using homotopy::ComplexDD;

std::vector<Complex> random_coordinates(std::mt19937_64& rng, double e_scale) {
  std::vector<Complex> w(kNumParameters);
  for (int k = 0; k < kTaskSpaceDimension; ++k) {
    w[k] = std::polar(1.0 + 0.3 * std::abs(testing::random_complex(rng)), 6.0 * std::abs(testing::random_complex(rng)));
    w[kTaskSpaceDimension + k] = testing::random_complex(rng, e_scale);
  }
  return w;
}

TEST(TaskSpaceSystem, EvaluatesTheSynthesisSystemAtTheMappedParameters) {
  std::mt19937_64 rng(41);
  const TaskSpaceSystem system;
  const SynthesisSystem full;
  EXPECT_EQ(system.num_parameters(), 40);
  EXPECT_NE(system.name(), full.name());  // MPI ranks tell the two apart by name
  const std::vector<Complex> w = random_coordinates(rng, 0.1);
  const std::vector<Complex> p = from_task_space_coordinates(w);
  for (int k = 0; k < kTaskSpaceDimension; ++k) {
    EXPECT_EQ(p[k], w[k]);
    EXPECT_NEAR(std::abs(p[kTaskSpaceDimension + k] * w[k] - (1.0 + w[kTaskSpaceDimension + k])), 0, 1e-14);
  }
  Unknowns x;
  for (auto& v : x) v = testing::random_complex(rng);
  std::array<Complex, 10> f, g;
  system.evaluate(x.data(), w.data(), f.data(), nullptr, nullptr);
  full.evaluate(x.data(), p.data(), g.data(), nullptr, nullptr);
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(std::abs(f[i] - g[i]), 0, 1e-12 * (1 + std::abs(g[i])));
}

TEST(TaskSpaceSystem, ParameterDerivativesMatchCentralDifferences) {
  std::mt19937_64 rng(42);
  const TaskSpaceSystem system;
  for (int trial = 0; trial < 3; ++trial) {
    const std::vector<Complex> w = random_coordinates(rng, 0.1);
    Unknowns x;
    for (auto& v : x) v = testing::random_complex(rng);
    std::vector<Complex> dw(kNumParameters);
    for (auto& v : dw) v = testing::random_complex(rng);
    std::array<Complex, 10> f, f2, fdp, fp, fm;
    std::vector<Complex> jp(10 * kNumParameters);
    system.evaluate(x.data(), w.data(), f.data(), nullptr, jp.data());
    system.evaluate_directional(x.data(), w.data(), dw.data(), f2.data(), nullptr, fdp.data());
    const double h = 1e-6;
    std::vector<Complex> wp = w, wm = w;
    for (int k = 0; k < kNumParameters; ++k) wp[k] += h * dw[k], wm[k] -= h * dw[k];
    system.evaluate(x.data(), wp.data(), fp.data(), nullptr, nullptr);
    system.evaluate(x.data(), wm.data(), fm.data(), nullptr, nullptr);
    for (int i = 0; i < 10; ++i) {
      const Complex fd = (fp[i] - fm[i]) / (2 * h);
      Complex contracted = 0;
      for (int k = 0; k < kNumParameters; ++k) contracted += jp[i + 10 * k] * dw[k];
      EXPECT_NEAR(std::abs(fd - fdp[i]), 0, 1e-7 * (1 + std::abs(fd))) << i;
      EXPECT_NEAR(std::abs(fd - contracted), 0, 1e-7 * (1 + std::abs(fd))) << i;
      EXPECT_NEAR(std::abs(f[i] - f2[i]), 0, 1e-12 * (1 + std::abs(f[i])));
    }
    // Double-double agrees with double.
    std::vector<ComplexDD> xd(x.begin(), x.end()), wd(w.begin(), w.end()), dwd(dw.begin(), dw.end()), fd(10), fdpd(10);
    system.evaluate_directional(xd.data(), wd.data(), dwd.data(), fd.data(), nullptr, fdpd.data());
    for (int i = 0; i < 10; ++i)
      EXPECT_NEAR(std::abs(static_cast<Complex>(fdpd[i]) - fdp[i]), 0, 1e-12 * (1 + std::abs(fdp[i])));
  }
}

// In double, evaluate_directional fills the lanes of the ten positions from w directly
// (mechanism/stephenson_lanes.h); evaluate goes through the 40 parameters and the generic template. The
// two agree in f, dF/dx (every entry: a lane or position mix-up shows here) and the contracted dF/dw.
TEST(TaskSpaceSystem, LaneEvaluationAgreesWithTheGenericOne) {
  std::mt19937_64 rng(43);
  const TaskSpaceSystem system;
  for (int trial = 0; trial < 3; ++trial) {
    const std::vector<Complex> w = random_coordinates(rng, trial == 0 ? 0.0 : 0.1);
    Unknowns x;
    for (auto& v : x) v = testing::random_complex(rng);
    std::vector<Complex> dw(kNumParameters);
    for (auto& v : dw) v = testing::random_complex(rng);
    std::array<Complex, 10> f, f2, fdp;
    std::vector<Complex> jx(100), jx2(100), jp(10 * kNumParameters);
    system.evaluate(x.data(), w.data(), f.data(), jx.data(), jp.data());
    system.evaluate_directional(x.data(), w.data(), dw.data(), f2.data(), jx2.data(), fdp.data());
    for (int i = 0; i < 10; ++i) {
      Complex contracted = 0;
      for (int k = 0; k < kNumParameters; ++k) contracted += jp[i + 10 * k] * dw[k];
      EXPECT_NEAR(std::abs(f[i] - f2[i]), 0, 1e-12 * (1 + std::abs(f[i]))) << i;
      EXPECT_NEAR(std::abs(contracted - fdp[i]), 0, 1e-12 * (1 + std::abs(contracted))) << i;
      for (int k = 0; k < 10; ++k)
        EXPECT_NEAR(std::abs(jx[i + 10 * k] - jx2[i + 10 * k]), 0, 1e-12 * (1 + std::abs(jx[i + 10 * k]))) << i << k;
    }
  }
}

// Four points on a line of w at once (the lock-step tracker's evaluation, in PairLanes), in both systems:
// every lane is the point's own evaluate_directional at w = a + tau_l d, and so is the System default
// (lane by lane), with and without the Jacobian and the directional derivative.
template <class Sys>
void expect_line_lanes_agree(const Sys& system, std::mt19937_64& rng, const std::vector<Complex>& a) {
  using Lanes = homotopy::ComplexLanes<4>;
  std::vector<Complex> d(kNumParameters);
  for (auto& v : d) v = testing::random_complex(rng, 0.3);
  Lanes tau, x[10];
  for (int l = 0; l < 4; ++l) {
    tau.set_lane(l, testing::random_complex(rng));
    for (auto& v : x) v.set_lane(l, testing::random_complex(rng));
  }
  Lanes f[10], fd[10], jx[100], f_default[10], fd_default[10], jx_default[100], f_alone[10];
  system.evaluate_on_line(x, a.data(), d.data(), tau, f, jx, fd);
  system.homotopy::System::evaluate_on_line(x, a.data(), d.data(), tau, f_default, jx_default, fd_default);
  system.evaluate_on_line(x, a.data(), d.data(), tau, f_alone, nullptr, nullptr);
  for (int l = 0; l < 4; ++l) {
    std::vector<Complex> p(kNumParameters), xl(10), fl(10), fdl(10), jl(100);
    for (int k = 0; k < kNumParameters; ++k) p[k] = a[k] + tau.lane(l) * d[k];
    for (int k = 0; k < 10; ++k) xl[k] = x[k].lane(l);
    system.evaluate_directional(xl.data(), p.data(), d.data(), fl.data(), jl.data(), fdl.data());
    auto near = [](Complex got, Complex want) { return std::abs(got - want) <= 1e-12 * (1 + std::abs(want)); };
    for (int i = 0; i < 10; ++i) {
      EXPECT_TRUE(near(f[i].lane(l), fl[i])) << "lane " << l << " f " << i;
      EXPECT_TRUE(near(f_alone[i].lane(l), fl[i])) << "lane " << l << " f " << i;
      EXPECT_TRUE(near(f_default[i].lane(l), fl[i])) << "lane " << l << " f " << i;
      EXPECT_TRUE(near(fd[i].lane(l), fdl[i])) << "lane " << l << " fd " << i;
      EXPECT_TRUE(near(fd_default[i].lane(l), fdl[i])) << "lane " << l << " fd " << i;
      for (int k = 0; k < 10; ++k) {
        EXPECT_TRUE(near(jx[i + 10 * k].lane(l), jl[i + 10 * k])) << "lane " << l << " jx " << i << "," << k;
        EXPECT_TRUE(near(jx_default[i + 10 * k].lane(l), jl[i + 10 * k])) << "lane " << l << " jx " << i << "," << k;
      }
    }
  }
}

TEST(TaskSpaceSystem, FourPointsOnALineAgreeWithOneAtATime) {
  std::mt19937_64 rng(45);
  const TaskSpaceSystem task_space;
  const SynthesisSystem full;
  EXPECT_TRUE(task_space.has_line_lanes());
  EXPECT_TRUE(full.has_line_lanes());
  for (int trial = 0; trial < 3; ++trial) {
    const std::vector<Complex> w = random_coordinates(rng, trial == 0 ? 0.0 : 0.1);
    expect_line_lanes_agree(task_space, rng, w);
    expect_line_lanes_agree(full, rng, from_task_space_coordinates(w));
  }
}

// Double-double goes through lanes of four (homotopy/dd_lanes.h) in both systems: a residual alone (the
// noisy corrector's), and f with dF/dx and the directional dF/dw (the second pass, the refinement's
// Newton step). The generic template gives the same to double-double accuracy, every entry (a lane or a
// position mixed up shows here).
TEST(TaskSpaceSystem, DoubleDoubleInLanesAgreesWithTheGenericOne) {
  std::mt19937_64 rng(44);
  const TaskSpaceSystem system;
  const SynthesisSystem full;
  const auto close = [](const ComplexDD& a, const ComplexDD& b) {
    return std::sqrt(homotopy::abs2(a - b)) <= 1e-28 * (1 + std::abs(static_cast<Complex>(b)));
  };
  // The lanes (evaluate_directional) against the generic template (evaluate, dF/dp contracted) at p.
  const auto check = [&](const homotopy::System& s, const std::vector<ComplexDD>& x, const std::vector<ComplexDD>& p,
                         const std::vector<ComplexDD>& dp, const char* which) {
    std::vector<ComplexDD> f(10), g(10), jx(100), jxg(100), fdp(10), jp(10 * kNumParameters);
    s.evaluate(x.data(), p.data(), g.data(), jxg.data(), jp.data());
    s.evaluate_directional(x.data(), p.data(), nullptr, f.data(), nullptr, nullptr);
    for (int i = 0; i < 10; ++i) {
      EXPECT_TRUE(close(f[i], g[i])) << which << " residual " << i;
      EXPECT_GT(std::abs(static_cast<Complex>(g[i])), 0);
    }
    s.evaluate_directional(x.data(), p.data(), dp.data(), f.data(), jx.data(), fdp.data());
    for (int i = 0; i < 10; ++i) {
      ComplexDD contracted(0.0);
      for (int k = 0; k < kNumParameters; ++k) contracted = contracted + jp[i + 10 * k] * dp[k];
      EXPECT_TRUE(close(f[i], g[i])) << which << " " << i;
      EXPECT_TRUE(close(fdp[i], contracted)) << which << " " << i;
      for (int k = 0; k < 10; ++k) EXPECT_TRUE(close(jx[i + 10 * k], jxg[i + 10 * k])) << which << " " << i << " " << k;
    }
  };
  for (int trial = 0; trial < 3; ++trial) {
    const std::vector<Complex> w = random_coordinates(rng, trial == 0 ? 0.0 : 0.1);
    std::vector<ComplexDD> xd(10), wd(w.begin(), w.end()), dw(kNumParameters), pd(kNumParameters);
    for (auto& v : xd) v = ComplexDD(testing::random_complex(rng));
    for (auto& v : dw) v = ComplexDD(testing::random_complex(rng));
    for (auto& v : pd) v = ComplexDD(testing::random_complex(rng));
    check(system, xd, wd, dw, "task space");
    check(full, xd, pd, dw, "40 parameters, off the task space");
  }
}

// The reason for the e coordinates: a real task as rounded to double is reproduced exactly in
// double-double, although conj(Q) != 1/Q in double.
TEST(TaskSpaceSystem, RealTaskIsExactInDoubleDouble) {
  std::mt19937_64 rng(43);
  const auto planted = plant_task(rng);
  ASSERT_TRUE(planted.has_value());
  const Parameters task = task_parameters(planted->tasks);
  const std::vector<Complex> p(task.begin(), task.end());
  EXPECT_TRUE(on_task_space(p));
  const std::vector<Complex> w = task_space_coordinates(p);
  int inexact_inverse = 0;
  for (int k = 0; k < kTaskSpaceDimension; ++k) {
    const int b = kTaskSpaceDimension + k;
    EXPECT_LT(std::abs(w[b]), 1e-15);  // on the task space up to rounding
    inexact_inverse += 1.0 / p[k] != p[b];
    const ComplexDD pb = (ComplexDD(1.0) + ComplexDD(w[b])) / ComplexDD(w[k]);
    EXPECT_LT(std::abs(static_cast<Complex>(pb - ComplexDD(p[b]))), 1e-30) << k;
  }
  EXPECT_GT(inexact_inverse, 0);  // else the test shows nothing
  // A complex task is off the task space.
  std::vector<Complex> off = p;
  off[25] *= Complex(1.0, 1e-3);
  EXPECT_FALSE(on_task_space(off));
  // embed_task_space lies on it; the coordinates invert.
  const std::vector<Complex> e = embed_task_space(w.data());
  EXPECT_TRUE(on_task_space(e));
  const std::vector<Complex> back = from_task_space_coordinates(task_space_coordinates(e));
  for (int k = 0; k < kNumParameters; ++k) EXPECT_NEAR(std::abs(back[k] - e[k]), 0, 1e-15);
}

}  // namespace
}  // namespace sixbar::mechanism
