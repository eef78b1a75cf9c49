#pragma once
// The solution set that synthesis starts from, provided for `sixbar design`: the cached task-space set, else
// the task-space set computed by monodromy within the task space (no complete set needed), with progress
// and checkpoints in the cache, so a killed run resumes.
#include "synthesis/generic_set.h"

namespace sixbar::app {

synthesis::GenericSet provide_synthesis_set(int threads, bool progress);

}  // namespace sixbar::app
