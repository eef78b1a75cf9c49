// Writes a Bertini input file in PHCpack's formats, for the side-by-side benchmark (run.py):
//   OUTDIR/target.phc  the system, expanded (PHCpack reads only polynomials), variables renamed v1..vn
//   OUTDIR/start.phc   the total-degree start system v_i^{d_i} - 1 with its prod d_i solutions, the
//                      start system sixbar's solve-system uses, for PHCpack's path tracker (phc -p)
// Usage: phc_files SYSTEM.input OUTDIR
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "homotopy/expanded_polynomial.h"
#include "homotopy/polynomial_system.h"

namespace {

using sixbar::homotopy::Complex;

int run(const std::filesystem::path& input, const std::filesystem::path& out_dir) {
  sixbar::homotopy::PolynomialSystem system = sixbar::homotopy::PolynomialSystem::from_file(input);
  const int n = system.num_variables();
  if (system.num_parameters() > 0) {
    std::fprintf(stderr, "phc_files: %s has parameters; PHCpack's blackbox needs numbers\n", input.c_str());
    return 2;
  }
  auto expanded = sixbar::homotopy::expand(system.parsed().graph, system.parsed().function_roots, n, {});
  if (!expanded) {
    std::fprintf(stderr, "phc_files: %s is not a polynomial system of manageable size\n", input.c_str());
    return 2;
  }
  std::vector<std::string> names;
  for (int k = 0; k < n; ++k) {
    std::string name = "v";
    name += std::to_string(k + 1);
    names.push_back(name);
  }
  std::filesystem::create_directories(out_dir);
  std::ofstream target(out_dir / "target.phc");
  target << n << "\n";
  for (const auto& p : *expanded) target << sixbar::homotopy::to_phc_text(p, names) << "\n";

  const std::vector<int> degrees = system.degrees();
  std::size_t count = 1;
  for (int d : degrees) count *= static_cast<std::size_t>(d);
  std::ofstream start(out_dir / "start.phc");
  start << n << "\n";
  for (int i = 0; i < n; ++i) start << " " << names[i] << "^" << degrees[i] << " - 1;\n";
  start << "\nTHE SOLUTIONS :\n" << count << " " << n << "\n" << std::string(75, '=') << "\n";
  char buf[128];
  for (std::size_t path = 0; path < count; ++path) {
    start << "solution " << path + 1 << " :\nt :  0.00000000000000E+00   0.00000000000000E+00\nm : 1\n"
          << "the solution for t :\n";
    std::size_t rest = path;
    for (int i = 0; i < n; ++i) {  // mixed-radix digits of the path index: roots of unity
      const double angle = 2 * std::numbers::pi * static_cast<double>(rest % degrees[i]) / degrees[i];
      rest /= static_cast<std::size_t>(degrees[i]);
      std::snprintf(buf, sizeof buf, " %s : %.14E  %.14E\n", names[i].c_str(), std::cos(angle), std::sin(angle));
      start << buf;
    }
    start << "== err :  0.000E+00 = rco :  1.000E+00 = res :  0.000E+00 ==\n";
  }
  std::printf("%s: %d variables, %zu start solutions\n", input.c_str(), n, count);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: phc_files SYSTEM.input OUTDIR\n");
    return 2;
  }
  try {
    return run(argv[1], argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "phc_files: %s\n", e.what());
    return 2;
  }
}
