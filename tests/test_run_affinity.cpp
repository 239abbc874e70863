#include "run_affinity.hpp"

#include <atomic>
#include <gtest/gtest.h>
#include <pthread.h>
#include <thread>

using namespace decimo::view;

TEST(RunAffinity, WorkerKeepsItsCoreTheOtherThreadsLeaveItAndAllGetTheirMaskBack) {
    cpu_set_t before;
    ASSERT_EQ(sched_getaffinity(0, sizeof before, &before), 0);
    if (CPU_COUNT(&before) < 2) GTEST_SKIP() << "one allowed core: nothing to split";

    RunAffinity a;
    std::atomic<bool> stop{false}, split{false};
    std::atomic<int> worker_cpu{-1};
    std::thread bystander([&] { // stands for llvmpipe's rasterisers
        while (!stop)
            std::this_thread::yield();
    });
    std::thread worker([&] {
        keep_others_off_this_core(a);
        worker_cpu = sched_getcpu();
        split = true;
        while (!stop)
            std::this_thread::yield();
    });
    while (!split)
        std::this_thread::yield();

    cpu_set_t own, main_mask, other_mask, overlap;
    pthread_getaffinity_np(worker.native_handle(), sizeof own, &own);
    pthread_getaffinity_np(pthread_self(), sizeof main_mask, &main_mask);
    pthread_getaffinity_np(bystander.native_handle(), sizeof other_mask, &other_mask);
    EXPECT_EQ(CPU_COUNT(&own), 1);
    EXPECT_TRUE(CPU_ISSET(worker_cpu, &own)); // the core it was on
    CPU_AND(&overlap, &own, &main_mask);
    EXPECT_EQ(CPU_COUNT(&overlap), 0);
    CPU_AND(&overlap, &own, &other_mask);
    EXPECT_EQ(CPU_COUNT(&overlap), 0);
    EXPECT_EQ(CPU_COUNT(&main_mask), CPU_COUNT(&before) - 1);

    stop = true;
    worker.join();
    EXPECT_TRUE(a.split);
    restore_affinity(a);
    EXPECT_FALSE(a.split);
    cpu_set_t now;
    pthread_getaffinity_np(bystander.native_handle(), sizeof now, &now);
    EXPECT_TRUE(CPU_EQUAL(&now, &before));
    pthread_getaffinity_np(pthread_self(), sizeof now, &now);
    EXPECT_TRUE(CPU_EQUAL(&now, &before));
    bystander.join();
}
