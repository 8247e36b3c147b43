#include "optim/ThreadPool.h"

#include <algorithm>
#include <string>
#include <system_error>

namespace fp {

ThreadPool::ThreadPool(int threads) {
    int n = threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
    for (int i = 1; i < n; ++i) {
        try {
            workers_.emplace_back([this] { workerLoop(); });
        } catch (const std::system_error& e) {
            // The system refused a thread (its limit, or memory for the stack): stop and join the ones that did
            // start, since the destructor does not run for a constructor that throws, then say how many could.
            stopAndJoin();
            throw ThreadStartError("cannot start thread " + std::to_string(i + 1) + " of " + std::to_string(n) + " (" + e.what() +
                                   "); " + std::to_string(i) + " could start");
        }
    }
}

ThreadPool::~ThreadPool() { stopAndJoin(); }

void ThreadPool::stopAndJoin() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    for (auto& t : workers_)
        if (t.joinable()) t.join();
    workers_.clear();
}

void ThreadPool::drain(std::unique_lock<std::mutex>& lock) {
    // Takes indices until none are left; the lock is held on entry and on return.
    while (next_ < count_) {
        const size_t i = next_++;
        const auto* body = body_;
        lock.unlock();
        (*body)(i);
        lock.lock();
        if (++finished_ == count_) done_.notify_all();
    }
}

void ThreadPool::workerLoop() {
    std::uint64_t seen = 0;
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
        wake_.wait(lock, [&] { return stop_ || (generation_ != seen && next_ < count_); });
        if (stop_) return;
        seen = generation_;
        drain(lock);
    }
}

void ThreadPool::parallelFor(size_t n, const std::function<void(size_t)>& body) {
    if (n == 0) return;
    if (workers_.empty() || n == 1) {
        for (size_t i = 0; i < n; ++i) body(i);
        return;
    }
    std::unique_lock<std::mutex> lock(mutex_);
    body_ = &body;
    count_ = n;
    next_ = 0;
    finished_ = 0;
    ++generation_;
    wake_.notify_all();
    drain(lock);
    done_.wait(lock, [&] { return finished_ == count_; });
    body_ = nullptr;
    count_ = 0;
}

} // namespace fp
