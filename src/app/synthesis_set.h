#pragma once
// The solution set that synthesis starts from, provided for `sixbar design`: the cached task-space set, else
// the task-space set computed by monodromy within the task space (no complete set needed), with progress
// and checkpoints in the cache, so a killed run resumes.
#include "synthesis/generic_set.h"

namespace sixbar::app {

synthesis::GenericSet provide_synthesis_set(int threads, bool progress);

// A line on stderr when `set` is a task-space set cached before its base point had the Q_j of equally
// spaced task positions (synthesis::at_equally_spaced_base): it serves every task, but more slowly, and
// `sixbar generic --task-space --force` replaces it.
void note_former_base_point(const synthesis::GenericSet& set, const char* command);

}  // namespace sixbar::app
