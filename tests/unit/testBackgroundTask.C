// core/BackgroundTask.H: the solver writes its time directories on it. The tasks must run one at a time and in
// the order started (a later write never overtakes an earlier one), run beside the caller (the loop steps on),
// and an error thrown on the task's thread must reach the caller once, at its next start() or wait().
#include <gtest/gtest.h>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>
#include "core/BackgroundTask.H"
#include "core/FatalError.H"

using namespace sph;

TEST(BackgroundTask, RunsTasksOneAtATimeInOrder) {
    BackgroundTask task;
    std::vector<int> order;
    std::atomic<int> running{0};
    int mostAtOnce = 0;
    for (int k = 0; k < 8; ++k)
        task.start([&, k] {
            mostAtOnce = std::max(mostAtOnce, ++running);
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
            order.push_back(k);
            --running;
        });
    task.wait();
    EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
    EXPECT_EQ(mostAtOnce, 1);
    EXPECT_GE(task.seconds(), 8 * 0.002);
}

TEST(BackgroundTask, RunsBesideTheCaller) {
    BackgroundTask task;
    std::atomic<bool> release{false}, done{false};
    task.start([&] {
        while (!release) std::this_thread::yield();
        done = true;
    });
    // start() returned while the task still waits for the caller: it is not run inline.
    EXPECT_FALSE(done);
    release = true;
    task.wait();
    EXPECT_TRUE(done);
}

TEST(BackgroundTask, RethrowsTheTasksErrorOnceInTheCaller) {
    BackgroundTask task;
    task.start([] { throw FatalError("disk full"); });
    try {
        task.wait();
        FAIL() << "the task's error was not rethrown";
    } catch (const FatalError& e) {
        EXPECT_NE(std::string(e.what()).find("disk full"), std::string::npos);
    }
    EXPECT_NO_THROW(task.wait());   // once: the error is not kept

    task.start([] { throw std::runtime_error("second"); });
    EXPECT_THROW(task.start([] {}), std::runtime_error);   // the next start reports it before it starts
    EXPECT_NO_THROW(task.wait());
}
