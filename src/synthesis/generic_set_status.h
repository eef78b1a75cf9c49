#pragma once
// How complete a generic solution set is: the monodromy's outcome when it was computed or closed, or
// `incomplete` for a task-space set derived from a complete set where some path did not end clean. The
// set file stores it as a word (docs/solution-set-format.md); the words are the file's, nowhere else.
#include <optional>
#include <string>

#include "homotopy/monodromy.h"

namespace sixbar::synthesis {

enum class GenericSetStatus { kSaturated, kTargetReached, kBudgetExhausted, kNoStart, kIncomplete };

GenericSetStatus generic_set_status(homotopy::MonodromyStatus status);
// The word of the set file: "saturated", "target_reached", "budget_exhausted", "no_start", "incomplete".
const char* to_string(GenericSetStatus status);
// The status of a word, or nothing for a word that is none of those.
std::optional<GenericSetStatus> parse_generic_set_status(const std::string& word);

}  // namespace sixbar::synthesis
