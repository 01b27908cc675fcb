// core/BackgroundTask.H: the solver writes its time directories on it. With capacity 1 the tasks must run one at a
// time and in the order started (a later write never overtakes an earlier one); with capacity k, never more than k
// at once, and as many as k side by side; they run beside the caller (the loop steps on), and an error thrown on a
// task's thread must reach the caller once, at the start() or wait() that finishes it.
#include <gtest/gtest.h>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>
#include "core/BackgroundTask.H"
#include "core/FatalError.H"
#include "solver/Run.H"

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

TEST(BackgroundTask, RunsUpToItsCapacitySideBySideAndNoMore) {
    for (int capacity : {2, 3}) {
        BackgroundTask task(capacity);
        EXPECT_EQ(task.capacity(), capacity);
        std::atomic<int> running{0}, mostAtOnce{0}, finished{0};
        // Each task holds its slot until `capacity` tasks run together (or a second has passed): the pool must let
        // that many run at once, and the count must never pass it.
        for (int k = 0; k < 4 * capacity; ++k)
            task.start([&] {
                const int now = ++running;
                int seen = mostAtOnce;
                while (now > seen && !mostAtOnce.compare_exchange_weak(seen, now)) {}
                const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(1);
                while (mostAtOnce < capacity && std::chrono::steady_clock::now() < until) std::this_thread::yield();
                --running;
                ++finished;
            });
        task.wait();
        EXPECT_EQ(finished, 4 * capacity);
        EXPECT_EQ(mostAtOnce, capacity) << "capacity " << capacity;
    }
}

TEST(BackgroundTask, MakeRoomLeavesASlotFreeAndAnErrorReachesTheCallerOnce) {
    BackgroundTask task(2);
    std::atomic<bool> release{false};
    task.start([&] {
        while (!release) std::this_thread::yield();
        throw FatalError("first writer failed");
    });
    task.start([&] { while (!release) std::this_thread::yield(); });
    release = true;
    // Both slots were taken: makeRoom finishes the oldest, whose error it rethrows; the second still runs or ran.
    EXPECT_THROW(task.makeRoom(), FatalError);
    EXPECT_NO_THROW(task.makeRoom());
    EXPECT_NO_THROW(task.wait());
    EXPECT_NO_THROW(task.wait());
}

// sphSolve's choice of writers (solver/Run.H): a CPU run keeps one, a GPU run takes a writer for each 4 host cores up
// to 4, and never more copies of the state than a quarter of the available memory holds (at least one writer).
TEST(WritersBeside, OneOnTheCpuAWriterForEachFourCoresOnAGpuWithinAQuarterOfTheMemory) {
    const double GB = 1e9;
    EXPECT_EQ(writersBeside(Backend::cpu, 64, 500 * GB, 0.1 * GB), 1);
    EXPECT_EQ(writersBeside(Backend::cuda, 16, 100 * GB, 0.1 * GB), 4);
    EXPECT_EQ(writersBeside(Backend::cuda, 128, 500 * GB, 0.1 * GB), 4);
    EXPECT_EQ(writersBeside(Backend::cuda, 8, 100 * GB, 0.1 * GB), 2);
    EXPECT_EQ(writersBeside(Backend::cuda, 2, 100 * GB, 0.1 * GB), 1);
    EXPECT_EQ(writersBeside(Backend::cuda, 16, 100 * GB, 10 * GB), 2);    // 25 GB holds two 10 GB copies
    EXPECT_EQ(writersBeside(Backend::cuda, 16, 100 * GB, 30 * GB), 1);    // not one: still one writer, as before
    EXPECT_EQ(writersBeside(Backend::cuda, 16, 0, 0), 1);
}
