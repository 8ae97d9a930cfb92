// The evaluator's worker pool: every item runs exactly once per call, on a valid slot.
#include "evaluation/WorkerPool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <vector>

using seastate::core::detail::WorkerPool;

TEST(WorkerPool, RunsEveryItemExactlyOnce) {
    for (int threads : {1, 2, 5}) {
        WorkerPool pool(threads);
        EXPECT_EQ(pool.threads(), threads);
        // Many short jobs back to back: a worker waking late must not run a finished job's items.
        for (std::size_t count : {0U, 1U, 3U, 64U, 1000U}) {
            for (int repeat = 0; repeat < 50; ++repeat) {
                std::vector<std::atomic<int>> runs(count);
                std::atomic<bool> badSlot{false};
                auto task = [&](std::size_t item, int slot) {
                    runs[item].fetch_add(1);
                    if (slot < 0 || slot >= threads) {
                        badSlot = true;
                    }
                };
                pool.run(count, task);
                for (std::size_t i = 0; i < count; ++i) {
                    ASSERT_EQ(runs[i].load(), 1) << "item " << i << " of " << count;
                }
                EXPECT_FALSE(badSlot.load());
            }
        }
    }
}
