#include "run_affinity.hpp"

#include <atomic>
#include <gtest/gtest.h>
#include <pthread.h>

using namespace decimo::view;

TEST(RunAffinity, WorkerGetsACoreTheOtherThreadsLeaveAndAllGetTheirMaskBack) {
    cpu_set_t before;
    ASSERT_EQ(sched_getaffinity(0, sizeof before, &before), 0);
    if (CPU_COUNT(&before) < 2) GTEST_SKIP() << "one allowed core: nothing to split";

    std::atomic<bool> stop{false};
    std::thread worker([&] {
        while (!stop)
            std::this_thread::yield();
    });
    std::thread bystander([&] { // stands for llvmpipe's rasterisers
        while (!stop)
            std::this_thread::yield();
    });
    RunAffinity a;
    keep_off_worker_core(worker, a);
    EXPECT_TRUE(a.split);

    cpu_set_t own, main_mask, other_mask;
    pthread_getaffinity_np(worker.native_handle(), sizeof own, &own);
    pthread_getaffinity_np(pthread_self(), sizeof main_mask, &main_mask);
    pthread_getaffinity_np(bystander.native_handle(), sizeof other_mask, &other_mask);
    EXPECT_EQ(CPU_COUNT(&own), 1);
    cpu_set_t overlap;
    CPU_AND(&overlap, &own, &main_mask);
    EXPECT_EQ(CPU_COUNT(&overlap), 0);
    CPU_AND(&overlap, &own, &other_mask);
    EXPECT_EQ(CPU_COUNT(&overlap), 0);
    EXPECT_EQ(CPU_COUNT(&main_mask), CPU_COUNT(&before) - 1);

    restore_affinity(a);
    EXPECT_FALSE(a.split);
    for (std::thread* t : {&worker, &bystander}) {
        cpu_set_t now;
        pthread_getaffinity_np(t->native_handle(), sizeof now, &now);
        EXPECT_TRUE(CPU_EQUAL(&now, &before));
    }
    pthread_getaffinity_np(pthread_self(), sizeof main_mask, &main_mask);
    EXPECT_TRUE(CPU_EQUAL(&main_mask, &before));
    stop = true;
    worker.join();
    bystander.join();
}
