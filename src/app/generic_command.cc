// `sixbar generic` computes the generic solution set of the Stephenson II system by monodromy (with
// --task-space, the task-space set: by monodromy within the task space, or derived from the complete set
// with --derive), and
// `sixbar export` writes a stored set as CSV and Bertini-style text (issue 5, docs/solution-set-format.md).
#include <cstdio>
#include <filesystem>
#include <string>

#include "app/command.h"
#include "app/monodromy_progress.h"
#include "app/duration.h"
#include "app/flag_checks.h"
#include "app/mpi_context.h"
#include "concurrency/thread_count.h"
#include "homotopy/solve.h"
#include "io/input_error.h"
#include "io/output_folder.h"
#include "synthesis/generic_set.h"
#include "synthesis/task_space_set.h"

namespace sixbar::app {
namespace {

namespace fs = std::filesystem;

struct GenericFlags {
  std::string out, checkpoint, budget, from;
  bool task_space = false, close = false, derive = false;
  int threads = 0, nodes = 2, edges_per_pair = 3;
  std::uint64_t seed = 1;
  std::size_t target_orbits = 0;
  double checkpoint_seconds = 30;
  bool resume = false, quiet = false, force = false;
};

// The arguments a resumed run needs beyond `--resume`: the output file and checkpoint, where not the default.
std::string resume_arguments(const GenericFlags& flags) {
  std::string args;
  if (!flags.out.empty()) args += " --out " + flags.out;
  if (!flags.checkpoint.empty()) args += " --checkpoint " + flags.checkpoint;
  return args;
}

// What a file at `path` holds, read before a run that would replace it (issue 26: no silent loss).
struct ExistingSet {
  bool present = false;
  std::string description;  // "a saturated set of 102 orbits", "not a readable set: ..."
  bool readable = false, saturated = false;
  std::size_t orbits = 0;
};

ExistingSet existing_set(const fs::path& path) {
  ExistingSet e;
  std::error_code ec;
  if (!fs::exists(path, ec)) return e;
  e.present = true;
  try {
    const synthesis::GenericSet set = synthesis::load_generic_set(path);
    e.readable = true;
    e.saturated = set.status == synthesis::GenericSetStatus::kSaturated;
    e.orbits = set.orbits();
    e.description = std::string("a ") + to_string(set.status) + " set of " + std::to_string(e.orbits) + " orbits";
  } catch (const io::InputError& error) {
    e.description = std::string("a file that is not a readable set (") + error.what() + ")";
  }
  return e;
}

// Before the long work: the outputs can be written, and a fresh run (no --resume) replaces neither a
// checkpoint it could resume from nor a saturated or unreadable set at --out, unless --force.
void check_before_run(const GenericFlags& flags, const fs::path& out, const fs::path& checkpoint) {
  io::check_output_file(out);
  io::check_output_file(checkpoint);
  if (flags.force || flags.resume) return;
  std::error_code ec;
  if (fs::exists(checkpoint, ec))
    throw io::InputError(checkpoint.string() + ": a checkpoint of an earlier run is there: continue it with " +
                         "--resume, or give --force to start over and replace it");
  const ExistingSet e = existing_set(out);
  if (e.present && (e.saturated || !e.readable))
    throw io::InputError(out.string() + ": holds " + e.description +
                         ": give --force to replace it, or another --out");
}

// Saves `set` at `out` unless that holds a more complete set (more orbits) and --force is not given; the
// run's state stays in its checkpoint either way.
void save_unless_less_complete(const GenericFlags& flags, const fs::path& out, const fs::path& checkpoint,
                               const synthesis::GenericSet& set) {
  const ExistingSet e = existing_set(out);
  const bool less = e.readable && e.orbits > set.orbits();
  if (less && !flags.force)
    throw io::InputError(out.string() + ": not replaced: it holds " + e.description + ", more complete than this " +
                         "run's " + to_string(set.status) + " set of " + std::to_string(set.orbits()) + " orbits; this run's " +
                         "state is kept in " + checkpoint.string() + " (continue with --resume) or give --force");
  synthesis::save_generic_set(out, set);
}


// Everything `generic --task-space` can refuse before its work: flags that do not go together, and an
// output that cannot be written or holds a set this run would replace (a fresh derivation writes `out`
// first; a closed set there has more orbits).
void check_task_space_run(const GenericFlags& flags, const fs::path& out, const fs::path& from,
                          const synthesis::GenericSet& full, const fs::path& checkpoint) {
  if (flags.resume && !flags.close)
    throw io::InputError("--task-space --resume: only closing (--close) keeps checkpoints to resume from");
  if (full.task_space && !flags.close)
    throw io::InputError("--task-space: " + from.string() + " is a task-space set already (--close closes it under monodromy)");
  if (flags.close) check_before_run(flags, out, checkpoint);
  io::check_output_file(out);
  if (const ExistingSet e = existing_set(out); e.present && !flags.resume && !flags.force)
    throw io::InputError(out.string() + ": holds " + e.description + ": give --force to replace it, or another --out" +
                         (flags.close ? ", or --resume to go on closing it" : ""));
  if (flags.resume && flags.close && !fs::exists(checkpoint))
    throw io::InputError("--resume: no checkpoint at " + checkpoint.string());
}

// `sixbar generic --task-space [--from FILE] [--out FILE] [--close [--resume]]`: the task-space set, derived
// from the complete set, and closed under monodromy.
void run_task_space(const GenericFlags& flags) {
  const fs::path out = flags.out.empty() ? synthesis::default_task_space_set_path() : fs::path(flags.out);
  // A resumed closing starts from the set written before the closing began (or from --from).
  const fs::path from = !flags.from.empty() ? fs::path(flags.from)
                        : flags.resume      ? out
                                            : synthesis::default_generic_set_path();
  if (flags.resume && !fs::exists(from))
    throw io::InputError("--task-space --close --resume: no task-space set at " + from.string() +
                         " (the closing starts from the set it writes there before it begins)");
  if (!fs::exists(from))
    throw io::InputError("--task-space: no complete generic set at " + from.string() +
                         ": compute it first with `sixbar generic` (or pass --from FILE)");
  const synthesis::GenericSet full = synthesis::load_generic_set(from);
  const fs::path checkpoint =
      flags.checkpoint.empty() ? fs::path(out.string() + ".checkpoint") : fs::path(flags.checkpoint);
  check_task_space_run(flags, out, from, full, checkpoint);
  const double budget = flags.budget.empty() ? 1e300 : parse_duration_seconds(flags.budget, "--budget");
  if (full.status != synthesis::GenericSetStatus::kSaturated && !flags.resume)
    std::fprintf(stderr, "sixbar generic: warning: %s is %s (%zu orbits): the task-space set will miss what it misses\n",
                 from.c_str(), to_string(full.status), full.orbits());
  synthesis::TaskSpaceSetOptions options;
  options.threads = local_threads(flags.threads);
  options.seed = flags.seed;
  options.progress = !flags.quiet;
  const auto remote = stephenson_remote_tracking(flags.threads);  // the complete set's paths: the full system
  options.remote = remote.get();
  synthesis::GenericSet set = full;
  if (!full.task_space) {
    std::fprintf(stderr, "sixbar generic: tracking the %zu orbits of %s to a random point of the task space\n",
                 full.orbits(), from.c_str());
    set = synthesis::derive_task_space_set(full, options);
    if (!flags.quiet) std::fputc('\n', stderr);
    if (flags.close) {  // kept, should the closing be interrupted: `--close --resume` starts from it
      save_unless_less_complete(flags, out, checkpoint, set);
      std::fprintf(stderr, "sixbar generic: the derived set (%zu orbits) written to %s\n", set.orbits(), out.c_str());
    }
  }
  if (flags.close) {
    std::fprintf(stderr, "sixbar generic: closing the %zu orbits under monodromy within the task space\n", set.orbits());
    synthesis::GenericSetOptions close;
    close.threads = options.threads;
    close.seed = flags.seed;
    close.checkpoint = checkpoint;
    close.checkpoint_seconds = flags.checkpoint_seconds;
    close.resume = flags.resume;
    std::fprintf(stderr, "sixbar generic: checkpoints in %s\n", close.checkpoint.c_str());
    close.budget_seconds = budget;
    if (!flags.quiet) close.progress = print_progress;
    const auto task_space_remote = stephenson_remote_tracking(flags.threads, /*task_space=*/true);
    close.remote = task_space_remote.get();
    set = synthesis::close_task_space_set(set, close);
    if (!flags.quiet) std::fputc('\n', stderr);
    const synthesis::ClosingStatistics& c = *set.statistics.closing;
    std::printf("closed: %zu orbits before, %zu after, %zu paths, %zu failed, %.1f s\n", c.orbits_before,
                c.orbits_after, c.paths_tracked, c.paths_failed, c.seconds);
    if (set.status == synthesis::GenericSetStatus::kBudgetExhausted)
      std::printf("the budget ran out before the set was closed: continue with `sixbar generic --task-space --close "
                  "--resume%s`\n",
                  resume_arguments(flags).c_str());
  }
  save_unless_less_complete(flags, out, checkpoint, set);
  // A task-space set always records its derivation; a default one stands in for a hand-made file's.
  const synthesis::DerivationStatistics st = set.statistics.derivation.value_or(synthesis::DerivationStatistics{});
  std::printf("status: %s\norbits: %zu\nsolutions: %zu\npaths: %zu (at infinity %zu, singular %zu, failed %zu, "
              "duplicate %zu)\nseconds: %.1f\nwritten: %s\n",
              to_string(set.status), set.orbits(), set.solutions(), st.paths, st.at_infinity, st.singular, st.failed,
              st.duplicate_paths, st.seconds, out.c_str());
}

// The options of a monodromy run (the complete set, or the task-space set computed directly), checked
// before its work begins.
synthesis::GenericSetOptions monodromy_run_options(const GenericFlags& flags, const fs::path& out) {
  synthesis::GenericSetOptions options;
  options.threads = local_threads(flags.threads);
  options.seed = flags.seed;
  options.target_orbits = flags.target_orbits;
  options.checkpoint = flags.checkpoint.empty() ? fs::path(out.string() + ".checkpoint") : fs::path(flags.checkpoint);
  options.resume = flags.resume;
  options.checkpoint_seconds = flags.checkpoint_seconds;
  options.nodes = flags.nodes;
  options.edges_per_pair = flags.edges_per_pair;
  if (std::string problem = homotopy::monodromy_graph_problem(flags.nodes, flags.edges_per_pair); !problem.empty())
    throw io::InputError("--nodes/--edges-per-pair: " + problem);
  if (!flags.budget.empty()) options.budget_seconds = parse_duration_seconds(flags.budget, "--budget");
  if (flags.resume && !fs::exists(options.checkpoint))
    throw io::InputError("--resume: no checkpoint at " + options.checkpoint.string());
  check_before_run(flags, out, options.checkpoint);
  if (!flags.quiet) options.progress = print_progress;
  return options;
}

void print_monodromy_result(const GenericFlags& flags, const synthesis::GenericSet& set, const fs::path& out,
                            const char* command) {
  const synthesis::MonodromyRunStatistics run = set.statistics.monodromy.value_or(synthesis::MonodromyRunStatistics{});
  std::printf("status: %s\norbits: %zu\nsolutions: %zu\nestimated orbits: %.0f\npaths tracked: %zu\npaths failed: %zu\n"
              "seconds: %.1f\nwritten: %s\n",
              to_string(set.status), set.orbits(), set.solutions(), set.estimated_orbits, run.paths_tracked,
              run.paths_failed, run.seconds, out.c_str());
  if (set.status == synthesis::GenericSetStatus::kBudgetExhausted)
    std::printf("the budget ran out before saturation: continue with `%s --resume%s`\n", command,
                resume_arguments(flags).c_str());
}

// `sixbar generic --task-space` without --derive, --from or --close: monodromy within the task space from
// start pairs on it, no complete set needed (synthesis::compute_task_space_set).
void run_task_space_direct(const GenericFlags& flags) {
  const fs::path out = flags.out.empty() ? synthesis::default_task_space_set_path() : fs::path(flags.out);
  synthesis::GenericSetOptions options = monodromy_run_options(flags, out);
  std::fprintf(stderr, "sixbar generic: monodromy within the task space, checkpoints in %s\n",
               options.checkpoint.c_str());
  const auto remote = stephenson_remote_tracking(flags.threads, /*task_space=*/true);
  options.remote = remote.get();
  const synthesis::GenericSet set = synthesis::compute_task_space_set(options);
  if (!flags.quiet) std::fputc('\n', stderr);
  save_unless_less_complete(flags, out, options.checkpoint, set);
  print_monodromy_result(flags, set, out, "sixbar generic --task-space");
}

void run_generic(const GenericFlags& flags) {
  if (flags.task_space) {
    if (flags.derive || flags.close || !flags.from.empty()) return run_task_space(flags);
    return run_task_space_direct(flags);
  }
  if (flags.derive) throw io::InputError("--derive: only with --task-space");
  const fs::path out = flags.out.empty() ? synthesis::default_generic_set_path() : fs::path(flags.out);
  synthesis::GenericSetOptions options = monodromy_run_options(flags, out);
  std::fprintf(stderr, "sixbar generic: monodromy on the Stephenson II system, checkpoints in %s\n",
               options.checkpoint.c_str());
  const auto remote = stephenson_remote_tracking(flags.threads);  // under mpirun: the other ranks' workers
  options.remote = remote.get();
  if (remote)
    std::fprintf(stderr, "sixbar generic: MPI, %d threads here and %d workers on %d other ranks\n",
                 concurrency::resolve_threads(options.threads), remote->slots(), remote->ranks());
  synthesis::GenericSet set = synthesis::compute_generic_set(options);
  if (!flags.quiet) std::fputc('\n', stderr);
  save_unless_less_complete(flags, out, options.checkpoint, set);
  print_monodromy_result(flags, set, out, "sixbar generic");
  if (remote) std::printf("paths tracked on other ranks: %zu\n", remote->paths_tracked());
}

const CommandRegistration generic_registration({"generic", 40, [](CLI::App& app) {
  auto flags = std::make_shared<GenericFlags>();
  auto* command = app.add_subcommand("generic", "Compute the generic solution set of the Stephenson II system (monodromy)");
  command->add_option("--out", flags->out, "Output file (default: the cache, see docs/generic-set.md)")
      ->check(non_empty());
  command->add_option("--threads", flags->threads, "Worker threads per rank (0: all cores, under mpirun the rank's share)")
      ->check(thread_count());
  command->add_option("--budget", flags->budget, "Wall-time budget, e.g. 90s, 15m, 2h (default: none)")
      ->check(non_empty());
  command->add_flag("--resume", flags->resume, "Continue from the checkpoint of an interrupted run");
  command->add_flag("--force", flags->force,
                    "Start over although a checkpoint is there, and replace a set at --out that is more complete");
  command->add_option("--checkpoint", flags->checkpoint, "Checkpoint file (default: OUT.checkpoint)")
      ->check(non_empty());
  command->add_option("--checkpoint-every", flags->checkpoint_seconds, "Seconds between checkpoints")
      ->capture_default_str()
      ->check(positive_number());
  command->add_option("--seed", flags->seed, "Random seed of the start pair and the loops")->check(unsigned_integer());
  command->add_option("--nodes", flags->nodes, "Parameter points of the monodromy graph, the base included")
      ->capture_default_str()
      ->check(CLI::Range(2, 8));
  command->add_option("--edges-per-pair", flags->edges_per_pair, "Gamma arcs joining each pair of graph nodes")
      ->capture_default_str()
      ->check(CLI::Range(1, 8));
  command->add_option("--target-orbits", flags->target_orbits, "Stop once this many orbits are known")
      ->check(unsigned_integer());
  command->add_flag("--quiet", flags->quiet, "No progress line on stderr");
  command->add_flag("--task-space", flags->task_space,
                    "The task-space set, by monodromy within the task space (default --out: the cache, see "
                    "docs/generic-set.md)");
  command->add_flag("--derive", flags->derive,
                    "With --task-space: derive it from the complete set instead (at --from, default the cache)");
  command->add_option("--from", flags->from, "With --task-space: the complete set, or a task-space set to close (default: the cache; with --resume, OUT)")
      ->check(non_empty());
  command->add_flag("--close", flags->close,
                    "With --task-space: then close the set under monodromy within the task space (--from may be a task-space set)");
  command->callback([flags] { run_generic(*flags); });
}});

const CommandRegistration export_registration({"export", 41, [](CLI::App& app) {
  auto file = std::make_shared<std::string>();
  auto dir = std::make_shared<std::string>();
  auto* command = app.add_subcommand("export", "Export a generic solution set as CSV and Bertini-style text");
  command->add_option("FILE", *file, "Generic set file (default: the cache)")->check(non_empty());
  command->add_option("--csv", *dir, "Output folder for solutions.csv, parameters.csv, finite_solutions")
      ->required()
      ->check(non_empty());
  command->callback([file, dir] {
    fs::path path = file->empty() ? synthesis::default_generic_set_path() : fs::path(*file);
    synthesis::GenericSet set = synthesis::load_generic_set(path);
    synthesis::export_generic_set(set, *dir);
    std::printf("exported %zu solutions (%zu orbits) to %s\n", set.solutions(), set.orbits(), dir->c_str());
  });
}});

}  // namespace
}  // namespace sixbar::app
