#include "synthesis/generic_set_status.h"

namespace sixbar::synthesis {

GenericSetStatus generic_set_status(homotopy::MonodromyStatus status) {
  switch (status) {
    case homotopy::MonodromyStatus::saturated: return GenericSetStatus::kSaturated;
    case homotopy::MonodromyStatus::target_reached: return GenericSetStatus::kTargetReached;
    case homotopy::MonodromyStatus::budget_exhausted: return GenericSetStatus::kBudgetExhausted;
    case homotopy::MonodromyStatus::no_start: return GenericSetStatus::kNoStart;
  }
  return GenericSetStatus::kNoStart;
}

const char* to_string(GenericSetStatus status) {
  switch (status) {
    case GenericSetStatus::kSaturated: return "saturated";
    case GenericSetStatus::kTargetReached: return "target_reached";
    case GenericSetStatus::kBudgetExhausted: return "budget_exhausted";
    case GenericSetStatus::kNoStart: return "no_start";
    case GenericSetStatus::kIncomplete: return "incomplete";
  }
  return "unknown";
}

std::optional<GenericSetStatus> parse_generic_set_status(const std::string& word) {
  for (GenericSetStatus s : {GenericSetStatus::kSaturated, GenericSetStatus::kTargetReached,
                             GenericSetStatus::kBudgetExhausted, GenericSetStatus::kNoStart,
                             GenericSetStatus::kIncomplete})
    if (word == to_string(s)) return s;
  return std::nullopt;
}

}  // namespace sixbar::synthesis
