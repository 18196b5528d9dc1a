#pragma once
// Work items (image rows, rows of tiles) interleaved over threads: the image circle is wider in the
// middle rows, so interleaving balances the load. Callers compute every item from its index alone, so
// results do not depend on the thread count.
#include <thread>
#include <vector>

namespace mvp::sim {

// Calls `item(i)` for every i in [0, count), on `threads` threads (the calling one included).
template <typename ItemFunction>
void parallelFor(int count, int threads, const ItemFunction& item) {
  const auto work = [&](int worker) {
    for (int i = worker; i < count; i += threads) item(i);
  };
  std::vector<std::thread> workers;
  for (int w = 1; w < threads; ++w) workers.emplace_back(work, w);
  work(0);
  for (auto& worker : workers) worker.join();
}

}  // namespace mvp::sim
