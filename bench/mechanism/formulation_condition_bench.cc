// How well the two formulations condition the same solutions (issue #27 item 1): for each planted case of
// a file (such as the bench's badly conditioned ones, bench/synthesis/cases/hard-conditioned-40.jsonl), the exact solution of its task as written (the
// planted linkage taken there by Newton in double-double, tests/support/planted_preimage.h), and the
// condition number of the Jacobian at it in the eliminated form (10 equations of degree 8 in the joint
// coordinates, mechanism/synthesis_system.h) and in the uneliminated one (70 quadratics with the loop
// variables, mechanism/uneliminated_system.h): as the tracker measures it (homotopy::condition_number),
// and with every row scaled to a largest entry of 1, which no choice of equation scaling can beat by more
// than the dimension.
// Usage: formulation_condition_bench CASES.jsonl
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "homotopy/linear_solver.h"
#include "mechanism/synthesis_system.h"
#include "mechanism/task_positions.h"
#include "mechanism/uneliminated_system.h"
#include "support/planted_cases.h"
#include "support/planted_preimage.h"
#include "synthesis/start_pair.h"

namespace {

using namespace sixbar;
using homotopy::Complex;

struct Conditions {
  double raw, rows_scaled;
};

// The two condition numbers of the n x n Jacobian j (row-major).
Conditions conditions(std::vector<Complex> j, int n) {
  homotopy::DenseLU<Complex> lu(n);
  std::vector<Complex> column(n);
  Conditions c{homotopy::condition_number(lu, j.data(), column.data()), 0};
  for (int r = 0; r < n; ++r) {
    double m = 0;
    for (int k = 0; k < n; ++k) m = std::max(m, std::abs(j[r * n + k]));
    if (m > 0)
      for (int k = 0; k < n; ++k) j[r * n + k] /= m;
  }
  c.rows_scaled = homotopy::condition_number(lu, j.data(), column.data());
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s CASES.jsonl\n", argv[0]);
    return 2;
  }
  const std::vector<mechanism::PlantedCase> cases = mechanism::read_planted_cases(argv[1]);
  synthesis::GenericSet route;  // the route's parameters only (planted_preimage needs no orbits)
  route.parameters = synthesis::random_start_pair(7).parameters;
  const mechanism::SynthesisSystem eliminated;
  const mechanism::UneliminatedSystem uneliminated;
  constexpr int n = mechanism::kNumUnknowns, m = mechanism::kUneliminatedSize;
  std::printf("%4s %9s %12s %12s %12s %12s\n", "case", "refined", "elim raw", "elim rows", "unelim raw",
              "unelim rows");
  for (std::size_t number = 0; number < cases.size(); ++number) {
    const mechanism::Linkage& planted = cases[number].linkage;
    const mechanism::TaskPositions& tasks = cases[number].tasks;
    const mechanism::Parameters p = mechanism::task_parameters(tasks);
    const synthesis::PlantedPreimage exact = synthesis::planted_preimage(p, planted, route, 1, false);
    mechanism::Unknowns x;
    std::copy_n(exact.at_task.x.begin(), n, x.begin());
    std::vector<Complex> f(m), jx(static_cast<std::size_t>(m) * m);
    eliminated.evaluate(x.data(), p.data(), f.data(), jx.data(), nullptr);
    const Conditions e = conditions({jx.begin(), jx.begin() + n * n}, n);
    const std::vector<Complex> y = mechanism::lift_unknowns(x, p);
    uneliminated.evaluate(y.data(), p.data(), f.data(), jx.data(), nullptr);
    const Conditions u = conditions(jx, m);
    std::printf("%4zu %9s %12.2e %12.2e %12.2e %12.2e\n", number, homotopy::to_string(exact.at_task.code), e.raw,
                e.rows_scaled, u.raw, u.rows_scaled);
  }
  return 0;
}
