// Job system: one shared queue under a mutex (why one: runtime/core/README.md); the waiting
// thread runs queued items itself instead of sleeping, which also makes nesting safe.
#include "penumbra/core/jobs.hpp"

#include <algorithm>
#include <exception>

namespace penumbra {

struct JobSystem::Batch {
    std::atomic<size_t> remaining{0};
    std::mutex error_mutex;
    std::exception_ptr error;
};

JobSystem::JobSystem(int workers) {
    if (workers < 0) workers = std::max(0, int(std::thread::hardware_concurrency()) - 1);
    threads_.reserve(size_t(workers));
    for (int i = 0; i < workers; ++i)
        threads_.emplace_back([this] { worker_loop(); });
}

JobSystem::~JobSystem() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    cv_.notify_all();
    for (auto& t : threads_)
        t.join();
}

void JobSystem::worker_loop() {
    for (;;) {
        std::function<void()> task;
        {
            std::unique_lock lock(mutex_);
            cv_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
            if (queue_.empty()) return; // stopping and drained
            task = std::move(queue_.front());
            queue_.pop_front();
        }
        task();
    }
}

bool JobSystem::run_one() {
    std::function<void()> task;
    {
        std::lock_guard lock(mutex_);
        if (queue_.empty()) return false;
        task = std::move(queue_.front());
        queue_.pop_front();
    }
    task();
    return true;
}

void JobSystem::wait_for(Batch& batch) {
    while (batch.remaining.load(std::memory_order_acquire) != 0) {
        if (!run_one()) std::this_thread::yield();
    }
    if (batch.error) std::rethrow_exception(batch.error);
}

void JobSystem::parallel_for(size_t count, size_t grain,
                             const std::function<void(size_t, size_t)>& fn) {
    if (count == 0) return;
    grain = std::max<size_t>(grain, 1);
    size_t max_chunks = concurrency() * 4; // a few chunks per thread balances uneven work
    size_t chunks = std::min((count + grain - 1) / grain, max_chunks);
    if (chunks <= 1 || threads_.empty()) {
        fn(0, count);
        return;
    }
    size_t per = (count + chunks - 1) / chunks;
    chunks = (count + per - 1) / per;

    Batch batch;
    batch.remaining.store(chunks);
    auto run_chunk = [&batch, &fn, per, count](size_t c) {
        size_t b = c * per, e = std::min(count, b + per);
        try {
            fn(b, e);
        } catch (...) {
            std::lock_guard lock(batch.error_mutex);
            if (!batch.error) batch.error = std::current_exception();
        }
        batch.remaining.fetch_sub(1, std::memory_order_acq_rel);
    };
    {
        std::lock_guard lock(mutex_);
        for (size_t c = 1; c < chunks; ++c)
            queue_.emplace_back([run_chunk, c] { run_chunk(c); });
    }
    cv_.notify_all();
    run_chunk(0);
    wait_for(batch);
}

void JobSystem::run_all(const std::vector<std::function<void()>>& tasks) {
    parallel_for(tasks.size(), 1, [&tasks](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i)
            tasks[i]();
    });
}

} // namespace penumbra
