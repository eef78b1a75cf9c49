#include "concurrency/thread_count.h"

#include <thread>

namespace sixbar::concurrency {

int available_cores() {
  const unsigned hw = std::thread::hardware_concurrency();
  return hw > 0 ? static_cast<int>(hw) : 1;
}

int resolve_threads(int requested) { return requested > 0 ? requested : available_cores(); }

}  // namespace sixbar::concurrency
