#pragma once
// The number of threads a requested count resolves to: the one place that reads the machine's cores.
namespace sixbar::concurrency {

// std::thread::hardware_concurrency, at least 1.
int available_cores();
// `requested` when positive, else all cores (0 = all cores); at least 1.
int resolve_threads(int requested);

}  // namespace sixbar::concurrency
