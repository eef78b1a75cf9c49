#include "app/synthesis_set.h"

#include <cstdio>
#include <filesystem>

#include "app/monodromy_progress.h"
#include "io/output_folder.h"
#include "synthesis/task_space_set.h"

namespace sixbar::app {

namespace fs = std::filesystem;

void note_former_base_point(const synthesis::GenericSet& set, const char* command) {
  if (!set.task_space || synthesis::at_equally_spaced_base(set)) return;
  std::fprintf(stderr, "%s: this task-space set predates the base point at equally spaced crank angles; "
               "synthesis from it took 12%% longer on the planted bench (`sixbar generic --task-space --force` "
               "recomputes it, about 2.5 min on 2 cores)\n", command);
}

synthesis::GenericSet provide_synthesis_set(int threads, bool progress) {
  const fs::path path = synthesis::default_task_space_set_path();
  if (fs::exists(path)) {
    synthesis::GenericSet set = synthesis::load_generic_set(path);
    note_former_base_point(set, "sixbar design");
    return set;
  }
  // Monodromy within the task space, no complete set first (synthesis::compute_task_space_set); the
  // checkpoint of an interrupted run is continued.
  synthesis::GenericSetOptions options;
  options.threads = threads;
  options.checkpoint = path.string() + ".checkpoint";
  options.resume = fs::exists(options.checkpoint);
  io::check_output_file(options.checkpoint);  // before the long work, not at its first checkpoint
  io::check_output_file(path);
  if (progress) options.progress = print_progress;
  std::fprintf(stderr, "sixbar design: computing the task-space solution set once for this machine (%s; "
               "checkpoints in %s)\n", options.resume ? "resuming" : "from the start", options.checkpoint.c_str());
  synthesis::GenericSet set = synthesis::compute_task_space_set(options);
  if (progress) std::fputc('\n', stderr);
  synthesis::save_generic_set(path, set);
  return set;
}

}  // namespace sixbar::app
