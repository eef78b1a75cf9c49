#pragma once
// The solution set that synthesis starts from, provided for `sixbar design`: the cached task-space set;
// else the task-space set derived from the cached complete set and closed; else the complete set computed
// first. Every long step shows progress and keeps checkpoints in the cache, so a killed run resumes.
#include "synthesis/generic_set.h"

namespace sixbar::app {

synthesis::GenericSet provide_synthesis_set(int threads, bool progress);

}  // namespace sixbar::app
