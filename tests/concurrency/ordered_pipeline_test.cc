// concurrency::OrderedPipeline: the sink sees every item once, in index order, one at a time, whatever
// order the workers finish in; no worker claims past the window; a failure reaches finish().
#include "concurrency/ordered_pipeline.h"

#include <atomic>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "concurrency/run_workers.h"

namespace sixbar::concurrency {
namespace {

struct Item {
  std::size_t index = 0;
  std::size_t value = 0;
};

// Workers that claim batches of 1..3 and finish them after a random delay, so items arrive out of order.
std::vector<Item> run(std::size_t count, std::size_t window, int workers, std::atomic<std::size_t>* max_ahead) {
  std::vector<Item> seen;
  std::atomic<int> in_sink{0};
  std::atomic<std::size_t> emitted{0};
  OrderedPipeline<Item> pipeline(count, window, [&](Item& item) {
    ++emitted;
    EXPECT_EQ(++in_sink, 1) << "the sink is entered by one thread at a time";
    seen.push_back(item);
    --in_sink;
  });
  run_workers(
      workers,
      [&](int w) {
        std::mt19937 rng(static_cast<unsigned>(w));
        for (;;) {
          const IndexRange r = pipeline.claim(1 + rng() % 3);
          if (r.empty()) return;
          if (max_ahead) {
            const std::size_t ahead = r.last - emitted.load();
            std::size_t prev = max_ahead->load();
            while (ahead > prev && !max_ahead->compare_exchange_weak(prev, ahead)) {}
          }
          std::this_thread::sleep_for(std::chrono::microseconds(rng() % 50));
          std::vector<Item> items(r.size());
          for (std::size_t k = 0; k < r.size(); ++k) items[k] = {r.first + k, (r.first + k) * 7};
          pipeline.deliver(r.first, std::span<Item>(items));
        }
      },
      [&] { pipeline.stop(); });
  pipeline.finish();
  return seen;
}

TEST(OrderedPipeline, TheSinkSeesEveryItemOnceInIndexOrder) {
  for (int workers : {1, 2, 4})
    for (std::size_t window : {1u, 3u, 64u}) {
      const std::vector<Item> seen = run(500, window, workers, nullptr);
      ASSERT_EQ(seen.size(), 500u);
      for (std::size_t i = 0; i < seen.size(); ++i) {
        ASSERT_EQ(seen[i].index, i) << workers << " workers, window " << window;
        ASSERT_EQ(seen[i].value, 7 * i);
      }
    }
}

TEST(OrderedPipeline, NoClaimReachesPastTheWindow) {
  std::atomic<std::size_t> max_ahead{0};
  run(2000, 8, 4, &max_ahead);
  // The test counts an item emitted when the sink has it; the pipeline once it leaves the ring, which is
  // up to one item (the one on its way to the sink) earlier.
  EXPECT_LE(max_ahead.load(), 8u + 1u);
  EXPECT_GT(max_ahead.load(), 0u);
}

TEST(OrderedPipeline, TryClaimRefusesAFullWindowAndAStopEndsTheClaims) {
  OrderedPipeline<Item> pipeline(10, 2, [](Item&) {});
  const auto a = pipeline.try_claim(5);
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->first, 0u);
  EXPECT_EQ(a->last, 2u);  // the window holds two
  EXPECT_FALSE(pipeline.try_claim(1).has_value());
  std::vector<Item> items{{0, 0}, {1, 0}};
  pipeline.deliver(0, std::span<Item>(items));
  const auto b = pipeline.try_claim(1);
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->first, 2u);
  pipeline.stop();
  EXPECT_TRUE(pipeline.claim(1).empty());
}

TEST(OrderedPipeline, AFailingSinkStopsTheRunAndFinishRethrows) {
  std::size_t sunk = 0;
  OrderedPipeline<Item> pipeline(100, 4, [&](Item& item) {
    if (item.index == 3) throw std::runtime_error("sink failed at 3");
    ++sunk;
  });
  run_workers(
      2,
      [&](int) {
        for (IndexRange r = pipeline.claim(1); !r.empty(); r = pipeline.claim(1)) {
          Item item{r.first, 0};
          pipeline.deliver(r.first, std::span<Item>(&item, 1));
        }
      },
      [&] { pipeline.stop(); });
  EXPECT_THROW(pipeline.finish(), std::runtime_error);
  EXPECT_EQ(sunk, 3u);
}

}  // namespace
}  // namespace sixbar::concurrency
