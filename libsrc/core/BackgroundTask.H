// Tasks on threads of their own, beside the caller: the solver's time loop hands over a time directory to write
// (a copy of the state) and steps on while it is written, so a GPU run does not wait for the VTK compression and
// the disk. At most `capacity` tasks run at once (1: one at a time, in the order started); starting one more first
// waits for the oldest. What a task throws is rethrown in the caller's thread by the start() or wait() that finishes
// it, where the run's error handling sees it.
#pragma once
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <thread>
#include "core/Stopwatch.H"

namespace sph {

class BackgroundTask {
public:
    explicit BackgroundTask(int capacity = 1) : capacity_(capacity < 1 ? 1 : capacity) {}
    BackgroundTask(const BackgroundTask&) = delete;
    BackgroundTask& operator=(const BackgroundTask&) = delete;
    // Joins the tasks still running; their errors, if any, are dropped (the caller is already leaving by another one).
    ~BackgroundTask() {
        for (const std::unique_ptr<Task>& t : running_)
            if (t->worker.joinable()) t->worker.join();
    }

    int capacity() const { return capacity_; }

    // Returns once fewer than capacity tasks run (the oldest finished first): a caller that copies what the next
    // task takes does so after this, so that no more than capacity copies are alive.
    void makeRoom() {
        while (static_cast<int>(running_.size()) >= capacity_) finishOldest();
    }

    void start(std::function<void()> task) {
        makeRoom();
        auto t = std::make_unique<Task>();
        Task* slot = t.get();
        slot->worker = std::thread([slot, task = std::move(task)] {
            const Stopwatch watch;
            try {
                task();
            } catch (...) {
                slot->error = std::current_exception();
            }
            slot->seconds = watch.seconds();
        });
        running_.push_back(std::move(t));
    }

    // Returns when no task runs; rethrows the first error among the tasks it finishes, once (the later ones still
    // run to their end: the next wait() finishes them).
    void wait() {
        while (!running_.empty()) finishOldest();
    }

    // Wall time the finished tasks took on their threads, summed (read after wait()).
    double seconds() const { return seconds_; }

private:
    struct Task {
        std::thread worker;
        std::exception_ptr error;
        double seconds = 0;   // written by the worker, read after the join that orders the two
    };

    void finishOldest() {
        const std::unique_ptr<Task> t = std::move(running_.front());
        running_.pop_front();
        t->worker.join();
        seconds_ += t->seconds;
        if (t->error) std::rethrow_exception(t->error);
    }

    int capacity_;
    std::deque<std::unique_ptr<Task>> running_;
    double seconds_ = 0;
};

} // namespace sph
