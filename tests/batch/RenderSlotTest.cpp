// Render slots bound how many workers use the GPU at once: with J slots, J acquire at once
// and the next waits until one is released (the kernel drops an flock when its holder closes
// it or dies, which is what makes a crashed worker harmless).
#include "batch/RenderSlot.h"

#include "support/TestData.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <optional>
#include <thread>

using namespace phasecast;
using namespace phasecast::app::batch;
using namespace std::chrono_literals;

TEST(RenderSlot, AtMostJobsHoldASlot) {
    const auto dir = test::scratchDir("batch-slots");
    ::setenv("PHASECAST_BATCH_SLOTS", RenderSlot::environmentValue(dir, 2).c_str(), 1);
    std::optional<RenderSlot> first(RenderSlot::acquire());
    std::optional<RenderSlot> second(RenderSlot::acquire());  // two slots: no wait
    std::atomic<bool> third{false};
    std::thread waiter([&] {
        const RenderSlot slot = RenderSlot::acquire();
        third = true;
    });
    std::this_thread::sleep_for(300ms);
    EXPECT_FALSE(third) << "a third worker got a slot while two were held";
    first.reset();  // a worker ends
    waiter.join();
    EXPECT_TRUE(third);
    ::unsetenv("PHASECAST_BATCH_SLOTS");
    const RenderSlot unlimited = RenderSlot::acquire();  // an item run by hand never waits
}
