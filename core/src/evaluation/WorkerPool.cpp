// The evaluator's worker pool: items claimed from one atomic counter tagged with the job's
// generation; the caller finishes the job alone if no worker wakes in time.
#include "evaluation/WorkerPool.h"

#include <new>
#include <system_error>

namespace seastate::core::detail {

WorkerPool::WorkerPool(int threads) {
    // Where no more threads can be had (a process or memory limit), the pool works with the ones
    // it got: the caller claims whatever no worker takes.
    for (int slot = 1; slot < threads; ++slot) {
        try {
            m_workers.emplace_back([this, slot] { work(slot); });
        } catch (const std::system_error&) {
            break;
        } catch (const std::bad_alloc&) {
            break;
        }
    }
}

WorkerPool::~WorkerPool() {
    {
        const std::lock_guard<std::mutex> lock(m_mutex);
        m_stop = true;
    }
    m_wake.notify_all();
    for (std::thread& t : m_workers) {
        t.join();
    }
}

bool WorkerPool::claim(std::uint32_t generation, std::size_t count, std::size_t& item) {
    std::uint64_t value = m_next.load(std::memory_order_relaxed);
    for (;;) {
        if ((value >> 32U) != generation || (value & 0xFFFFFFFFU) >= count) {
            return false;
        }
        if (m_next.compare_exchange_weak(value, value + 1, std::memory_order_acq_rel)) {
            item = static_cast<std::size_t>(value & 0xFFFFFFFFU);
            return true;
        }
    }
}

void WorkerPool::runErased(std::size_t count, void* context, Invoke invoke) {
    if (count == 0) {
        return;
    }
    std::uint32_t generation = 0;
    {
        const std::lock_guard<std::mutex> lock(m_mutex);
        generation = ++m_generation;
        m_count = count;
        m_context = context;
        m_invoke = invoke;
        m_done.store(0, std::memory_order_relaxed);
        m_next.store(static_cast<std::uint64_t>(generation) << 32U, std::memory_order_release);
    }
    if (!m_workers.empty() && count > 1) {
        m_wake.notify_all();
    }
    std::size_t item = 0;
    while (claim(generation, count, item)) {
        invoke(context, item, 0);
        m_done.fetch_add(1, std::memory_order_acq_rel);
    }
    // Items still running on workers: wait, yielding the core to whoever holds it.
    while (m_done.load(std::memory_order_acquire) != count) {
        std::this_thread::yield();
    }
}

void WorkerPool::work(int slot) {
    std::uint32_t seen = 0;
    for (;;) {
        std::uint32_t generation = 0;
        std::size_t count = 0;
        void* context = nullptr;
        Invoke invoke = nullptr;
        {
            std::unique_lock<std::mutex> lock(m_mutex);
            m_wake.wait(lock, [&] { return m_stop || m_generation != seen; });
            if (m_stop) {
                return;
            }
            seen = generation = m_generation;
            count = m_count;
            context = m_context;
            invoke = m_invoke;
        }
        std::size_t item = 0;
        while (claim(generation, count, item)) {
            invoke(context, item, slot);
            m_done.fetch_add(1, std::memory_order_acq_rel);
        }
    }
}

} // namespace seastate::core::detail
