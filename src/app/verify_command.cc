// `sixbar verify SET [--against OTHER]`: a repeatable cross-check of a stored generic set (residuals,
// conditions, closure under the group, distinct solutions) and, with --against, the orbits two sets at
// the same parameters do not share (docs/generic-set.md). The checks are synthesis::verify_generic_set.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/command.h"
#include "app/flag_checks.h"
#include "io/input_error.h"
#include "synthesis/generic_set.h"
#include "synthesis/verify_generic_set.h"

namespace sixbar::app {
namespace {

namespace fs = std::filesystem;

// Exit code of a set that fails a check (2 is bad input, main.cc).
constexpr int kCheckFailed = 3;
constexpr std::size_t kListed = 10;  // orbit indices listed per difference

struct VerifyFlags {
  std::string set, against;
  double residual_tolerance = synthesis::VerifyOptions{}.residual_tolerance;
  double duplicate_tolerance = synthesis::VerifyOptions{}.duplicate_tolerance;
  bool json = false;
};

// JSON numbers cannot be infinite: a singular Jacobian or a non-finite residual is written as null.
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string listed(const std::vector<std::size_t>& orbits) {
  std::string s;
  for (std::size_t k = 0; k < orbits.size() && k < kListed; ++k) s += (k ? ", " : "") + std::to_string(orbits[k]);
  if (orbits.size() > kListed) s += ", ...";
  return s;
}

void run_verify(const VerifyFlags& flags) {
  const fs::path path = flags.set.empty() ? synthesis::default_generic_set_path() : fs::path(flags.set);
  const synthesis::GenericSet set = synthesis::load_generic_set(path);  // checks the checksum
  synthesis::GenericSet other;
  synthesis::GenericSetComparison comparison;
  const bool against = !flags.against.empty();
  if (against) {
    other = synthesis::load_generic_set(flags.against);
    comparison = synthesis::compare_generic_sets(set, other, flags.duplicate_tolerance);
    if (!comparison.same_parameters) {
      char difference[32];
      std::snprintf(difference, sizeof difference, "%.3g", comparison.parameter_difference);
      throw io::InputError("--against: " + flags.against + " is a set at other parameters than " + path.string() +
                           " (relative difference " + difference +
                           "): its solutions cannot be compared without tracking");
    }
  }
  synthesis::VerifyOptions options;
  options.residual_tolerance = flags.residual_tolerance;
  options.duplicate_tolerance = flags.duplicate_tolerance;
  const synthesis::GenericSetVerification v = synthesis::verify_generic_set(set, options);

  std::vector<std::string> failures = v.failures();
  const bool differs = against && (!comparison.only_in_first.empty() || !comparison.only_in_second.empty());
  if (differs) failures.push_back("against");

  if (flags.json) {
    nlohmann::json report = {
        {"file", path.string()},
        {"status", to_string(set.status)},
        {"orbits", v.orbits},
        {"solutions", v.solutions},
        {"residual", {{"max", number(v.max_residual)},
                      {"worst_solution", v.worst_residual_solution},
                      {"tolerance", options.residual_tolerance},
                      {"above_tolerance", v.residuals_above_tolerance},
                      {"rounding_limited", v.residuals_rounding_limited}}},
        {"condition", {{"max", number(v.max_condition)}, {"worst_solution", v.worst_condition_solution}}},
        {"orbits_check",
         {{"degenerate", v.degenerate_orbits}, {"with_repeated_members", v.orbits_with_repeated_members}}},
        {"duplicates", {{"tolerance", options.duplicate_tolerance},
                        {"orbits", v.duplicate_orbits},
                        {"solutions", v.duplicate_solutions},
                        {"examples", v.duplicate_orbit_examples}}},
        {"failed", failures},
        {"passed", failures.empty()}};
    if (against)
      report["against"] = {{"file", flags.against},
                           {"orbits", other.orbits()},
                           {"parameter_difference", comparison.parameter_difference},
                           {"only_in_set", comparison.only_in_first},
                           {"only_in_other", comparison.only_in_second}};
    std::printf("%s\n", report.dump(2).c_str());
  } else {
    auto mark = [](bool ok) { return ok ? "ok" : "FAILED"; };
    std::printf("set: %s: %zu orbits (%zu solutions), %s\n", path.c_str(), v.orbits, v.solutions, to_string(set.status));
    std::printf("residual: max %.2e (solution %zu, orbit %zu), %zu above %.1e", v.max_residual,
                v.worst_residual_solution, v.worst_residual_solution / mechanism::kOrbitSize, v.residuals_above_tolerance,
                options.residual_tolerance);
    if (v.residuals_rounding_limited > 0)
      std::printf(" (%zu more only through rounding: double-double Newton returns them unchanged)",
                  v.residuals_rounding_limited);
    std::printf(": %s\n", mark(v.residuals_above_tolerance == 0));
    std::printf("condition: max %.2e (solution %zu, orbit %zu)\n", v.max_condition, v.worst_condition_solution,
                v.worst_condition_solution / mechanism::kOrbitSize);
    std::printf("orbits: %zu degenerate (a group map undefined), %zu with repeated members: %s\n",
                v.degenerate_orbits, v.orbits_with_repeated_members,
                mark(v.degenerate_orbits == 0 && v.orbits_with_repeated_members == 0));
    std::printf("duplicates: %zu orbits repeat an earlier orbit (%zu solutions) at %.1e%s%s: %s\n", v.duplicate_orbits,
                v.duplicate_solutions, options.duplicate_tolerance, v.duplicate_orbits ? ", orbits " : "",
                listed(v.duplicate_orbit_examples).c_str(), mark(v.duplicate_orbits == 0));
    if (against) {
      std::printf("against: %s: %zu orbits, same parameters\n", flags.against.c_str(), other.orbits());
      std::printf("  %zu orbits only in %s%s%s\n", comparison.only_in_first.size(), path.c_str(),
                  comparison.only_in_first.empty() ? "" : ": ", listed(comparison.only_in_first).c_str());
      std::printf("  %zu orbits only in %s%s%s\n", comparison.only_in_second.size(), flags.against.c_str(),
                  comparison.only_in_second.empty() ? "" : ": ", listed(comparison.only_in_second).c_str());
      std::printf("against: %s\n", mark(!differs));
    }
    std::printf("%s\n", failures.empty() ? "verified" : "FAILED");
  }
  std::fflush(stdout);
  if (failures.empty()) return;
  std::string names;
  for (const auto& f : failures) names += (names.empty() ? "" : ", ") + f;
  std::fprintf(stderr, "sixbar verify: %s: failed check%s: %s\n", path.c_str(), failures.size() > 1 ? "s" : "",
               names.c_str());
  throw CLI::RuntimeError(kCheckFailed);  // main returns the code, printing nothing more
}

const CommandRegistration registration({"verify", 42, [](CLI::App& app) {
  auto flags = std::make_shared<VerifyFlags>();
  auto* command = app.add_subcommand(
      "verify", "Check a generic solution set: residuals, closure under the group, no duplicates; compare two sets");
  command->add_option("SET", flags->set, "Generic set file (default: the cache)")->check(non_empty());
  command->add_option("--against", flags->against, "Another set at the same parameters: report the orbits not shared")
      ->check(non_empty());
  command->add_option("--residual-tolerance", flags->residual_tolerance,
                      "Largest relative residual of a solution (mechanism::relative_residual)")
      ->capture_default_str()
      ->check(positive_number());
  command->add_option("--duplicate-tolerance", flags->duplicate_tolerance,
                      "Relative distance below which two solutions are the same")
      ->capture_default_str()
      ->check(positive_number());
  command->add_flag("--json", flags->json, "Print the report as JSON");
  command->callback([flags] { run_verify(*flags); });
}});

}  // namespace
}  // namespace sixbar::app
