// SPDX-License-Identifier: BSD-3-Clause
// ParallelFor: every item once, results gathered in item order, progress to the end, failures
// passed on; and the index build it runs gives the serial build's bytes.
#include "Core/Parallel.h"
#include "Index/IndexFile.h"
#include "TestData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace mocap
{

TEST(ParallelTest, EveryItemOnceWhateverTheThreadCount)
{
  for (int threads : { 1, 2, 3, 8 })
  {
    std::vector<int> seen(1000, 0);
    std::vector<std::size_t> progress;
    ParallelFor(
      seen.size(), threads, [&](std::size_t i) { seen[i] += static_cast<int>(i) + 1; },
      [&](std::size_t done, std::size_t count)
      {
        EXPECT_EQ(count, seen.size());
        progress.push_back(done);
      });
    for (std::size_t i = 0; i < seen.size(); ++i)
    {
      ASSERT_EQ(seen[i], static_cast<int>(i) + 1) << threads << " threads, item " << i;
    }
    ASSERT_FALSE(progress.empty());
    EXPECT_EQ(progress.back(), seen.size()) << threads << " threads";
    EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  }
}

TEST(ParallelTest, ItemsRunOnSeveralThreadsAtOnce)
{
  // Two items that wait for each other finish only when two threads run them at once.
  std::atomic<int> arrived{ 0 };
  ParallelFor(2, 2,
    [&](std::size_t)
    {
      ++arrived;
      while (arrived < 2)
      {
        std::this_thread::yield();
      }
    });
  EXPECT_EQ(arrived, 2);
  EXPECT_EQ(ThreadCount(4, 2), 2u) << "no more threads than items";
  EXPECT_EQ(ThreadCount(1, 100), 1u);
  EXPECT_GE(ThreadCount(0, 100), 1u);
  EXPECT_EQ(ThreadCount(0, 0), 1u);
}

TEST(ParallelTest, AFailureIsRethrownAfterTheThreadsJoin)
{
  for (int threads : { 1, 2 })
  {
    std::atomic<int> ran{ 0 };
    EXPECT_THROW(ParallelFor(100, threads,
                   [&](std::size_t i)
                   {
                     ++ran;
                     if (i == 10)
                     {
                       throw std::runtime_error("item 10");
                     }
                     // Work that takes time: another thread cannot run out the items in the
                     // moment the failure takes to be seen (it did, under load).
                     std::this_thread::sleep_for(std::chrono::milliseconds(1));
                   }),
      std::runtime_error);
    EXPECT_LT(ran, 100) << "items stop being handed out after a failure";
  }
}

// In order: every item consumed once, in item order, on the calling thread, each only after it
// finished; a consumer's failure stops the work and is what the call throws.
TEST(ParallelTest, InOrderConsumesEachItemOnceInItemOrder)
{
  for (int threads : { 1, 2, 4 })
  {
    std::vector<std::atomic<bool>> finished(500);
    std::vector<std::size_t> consumed;
    const std::thread::id caller = std::this_thread::get_id();
    ParallelForInOrder(
      finished.size(), threads,
      [&](std::size_t i)
      {
        if (i % 7 == 0)
        {
          std::this_thread::sleep_for(std::chrono::microseconds(200)); // later than its followers
        }
        finished[i] = true;
      },
      [&](std::size_t i)
      {
        EXPECT_TRUE(finished[i].load());
        EXPECT_EQ(std::this_thread::get_id(), caller);
        consumed.push_back(i);
      });
    ASSERT_EQ(consumed.size(), finished.size()) << threads << " threads";
    for (std::size_t i = 0; i < consumed.size(); ++i)
    {
      ASSERT_EQ(consumed[i], i) << threads << " threads";
    }
  }
  std::atomic<std::size_t> worked{ 0 };
  EXPECT_THROW(ParallelForInOrder(
                 10000, 2,
                 [&](std::size_t)
                 {
                   std::this_thread::sleep_for(std::chrono::microseconds(20));
                   ++worked;
                 },
                 [&](std::size_t i)
                 {
                   if (i == 3)
                   {
                     throw std::logic_error("the consumer's");
                   }
                 }),
    std::logic_error);
  EXPECT_LT(worked.load(), 10000u);
}

TEST(ParallelTest, IndexBuildOnTwoThreadsEqualsTheSerialOne)
{
  const MotionDatabase serial = test::IndexOf({ "hdm05/squat1Reps", "cmu-bvh/07" }, 1);
  const MotionDatabase parallel = test::IndexOf({ "hdm05/squat1Reps", "cmu-bvh/07" }, 2);
  ASSERT_EQ(serial.Documents.size(), 48u);
  EXPECT_EQ(SerializeDatabase(parallel), SerializeDatabase(serial));
}

} // namespace mocap
