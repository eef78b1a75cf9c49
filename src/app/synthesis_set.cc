#include "app/synthesis_set.h"

#include <cstdio>
#include <filesystem>

#include "app/monodromy_progress.h"
#include "io/output_folder.h"
#include "synthesis/task_space_set.h"

namespace sixbar::app {

namespace {

namespace fs = std::filesystem;

synthesis::GenericSet complete_set(int threads, bool progress) {
  const fs::path path = synthesis::default_generic_set_path();
  if (fs::exists(path)) return synthesis::load_generic_set(path);
  synthesis::GenericSetOptions options;
  options.threads = threads;
  options.checkpoint = path.string() + ".checkpoint";
  options.resume = fs::exists(options.checkpoint);
  io::check_output_file(options.checkpoint);  // before the long work, not at its first checkpoint
  io::check_output_file(path);
  if (progress) options.progress = print_progress;
  std::fprintf(stderr, "sixbar design: computing the generic solution set once for this machine (%s; checkpoints "
               "in %s)\n", options.resume ? "resuming" : "from the start", options.checkpoint.c_str());
  synthesis::GenericSet set = synthesis::compute_generic_set(options);
  if (progress) std::fputc('\n', stderr);
  synthesis::save_generic_set(path, set);
  return set;
}

}  // namespace

synthesis::GenericSet provide_synthesis_set(int threads, bool progress) {
  const fs::path path = synthesis::default_task_space_set_path();
  if (fs::exists(path)) return synthesis::load_generic_set(path);
  const synthesis::GenericSet full = complete_set(threads, progress);
  synthesis::TaskSpaceSetOptions derive;
  derive.threads = threads;
  derive.progress = progress;
  std::fprintf(stderr, "sixbar design: deriving the task-space set from the %zu orbits of the complete set\n", full.orbits());
  synthesis::GenericSet set = synthesis::derive_task_space_set(full, derive);
  synthesis::GenericSetOptions close;
  close.threads = threads;
  close.checkpoint = path.string() + ".checkpoint";
  close.resume = fs::exists(close.checkpoint);
  io::check_output_file(close.checkpoint);
  io::check_output_file(path);
  if (progress) close.progress = print_progress;
  std::fprintf(stderr, "\nsixbar design: closing the task-space set under monodromy (checkpoints in %s)\n",
               close.checkpoint.c_str());
  set = synthesis::close_task_space_set(set, close);
  if (progress) std::fputc('\n', stderr);
  synthesis::save_generic_set(path, set);
  return set;
}

}  // namespace sixbar::app
