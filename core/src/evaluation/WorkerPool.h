// A small pool of worker threads for the evaluator's items. The calling thread works too, and a
// call ends when every item is done, not when every worker has checked in: on a machine shared
// with other processes a descheduled worker costs at most the item it holds, never a frame.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace seastate::core::detail {

class WorkerPool {
public:
    /// A pool running jobs on `threads` threads in all: the caller and threads - 1 workers.
    explicit WorkerPool(int threads);
    ~WorkerPool();
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    int threads() const { return static_cast<int>(m_workers.size()) + 1; }

    /// Runs task(item, slot) for item in [0, count), each exactly once, and returns when all are
    /// done. slot in [0, threads()) identifies the running thread (0 = the caller), for
    /// per-thread buffers. Not reentrant; one caller at a time. The task must not throw.
    template <typename Task>
    void run(std::size_t count, Task& task) {
        runErased(count, &task, [](void* context, std::size_t item, int slot) {
            (*static_cast<Task*>(context))(item, slot);
        });
    }

private:
    using Invoke = void (*)(void*, std::size_t, int);
    void runErased(std::size_t count, void* context, Invoke invoke);
    void work(int slot);
    // Claims the next item of job `generation`; false when it has none left or is over.
    bool claim(std::uint32_t generation, std::size_t count, std::size_t& item);

    std::vector<std::thread> m_workers;
    std::mutex m_mutex;
    std::condition_variable m_wake;
    bool m_stop = false;
    // The current job, published under m_mutex.
    std::uint32_t m_generation = 0;
    std::size_t m_count = 0;
    void* m_context = nullptr;
    Invoke m_invoke = nullptr;
    // (generation << 32) | next item: a worker holding an older job cannot claim a newer one's.
    std::atomic<std::uint64_t> m_next{0};
    std::atomic<std::size_t> m_done{0};
};

} // namespace seastate::core::detail
