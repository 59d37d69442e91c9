// SPDX-License-Identifier: BSD-3-Clause
#include "Core/Parallel.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace mocap
{

std::size_t ThreadCount(int requested, std::size_t items)
{
  const std::size_t hardware = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t wanted = requested > 0 ? static_cast<std::size_t>(requested) : hardware;
  return std::max<std::size_t>(1, std::min(wanted, items));
}

void ParallelFor(std::size_t count, int threads, const std::function<void(std::size_t)>& work,
  const std::function<void(std::size_t, std::size_t)>& progress)
{
  const std::size_t threadCount = ThreadCount(threads, count);
  if (threadCount == 1)
  {
    // Serial: on the calling thread, in item order.
    for (std::size_t i = 0; i < count; ++i)
    {
      work(i);
      if (progress)
      {
        progress(i + 1, count);
      }
    }
    return;
  }
  std::atomic<std::size_t> next{ 0 };
  std::atomic<bool> stopped{ false };
  std::exception_ptr failure;
  std::size_t done = 0, exited = 0;
  std::mutex mutex;
  std::condition_variable changed;
  const auto run = [&]
  {
    for (std::size_t i = next++; i < count && !stopped; i = next++)
    {
      try
      {
        work(i);
      }
      catch (...)
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure)
        {
          failure = std::current_exception();
        }
        stopped = true;
      }
      std::lock_guard<std::mutex> lock(mutex);
      ++done;
      changed.notify_one();
    }
    std::lock_guard<std::mutex> lock(mutex);
    ++exited;
    changed.notify_one();
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < threadCount; ++t)
  {
    pool.emplace_back(run);
  }
  {
    std::unique_lock<std::mutex> lock(mutex);
    for (std::size_t reported = 0;;)
    {
      changed.wait(lock, [&] { return done > reported || exited == threadCount; });
      if (done > reported)
      {
        reported = done;
        if (progress && !failure)
        {
          lock.unlock();
          progress(reported, count);
          lock.lock();
        }
        continue;
      }
      break; // every thread has exited and every finished item was reported
    }
  }
  for (std::thread& thread : pool)
  {
    thread.join();
  }
  if (failure)
  {
    std::rethrow_exception(failure);
  }
}

void ParallelForInOrder(std::size_t count, int threads,
  const std::function<void(std::size_t)>& work, const std::function<void(std::size_t)>& consume,
  const std::function<void(std::size_t, std::size_t)>& progress)
{
  const std::unique_ptr<std::atomic<bool>[]> done(new std::atomic<bool>[count]);
  for (std::size_t i = 0; i < count; ++i)
  {
    done[i].store(false, std::memory_order_relaxed);
  }
  std::size_t next = 0; // the first item not consumed yet
  const auto consumeReady = [&]
  {
    for (; next < count && done[next].load(std::memory_order_acquire); ++next)
    {
      consume(next);
    }
  };
  // A failed consumer stops the work as a failed item would: through the work's exception.
  std::atomic<bool> consumerFailed{ false };
  std::exception_ptr consumerFailure;
  try
  {
    ParallelFor(
      count, threads,
      [&](std::size_t i)
      {
        if (consumerFailed.load())
        {
          throw std::runtime_error("stopped by the consumer");
        }
        work(i);
        done[i].store(true, std::memory_order_release);
      },
      [&](std::size_t finished, std::size_t total)
      {
        if (consumerFailed.load())
        {
          return;
        }
        try
        {
          consumeReady();
        }
        catch (...)
        {
          consumerFailure = std::current_exception();
          consumerFailed = true;
          return;
        }
        if (progress)
        {
          progress(finished, total);
        }
      });
  }
  catch (...)
  {
    if (!consumerFailure)
    {
      throw;
    }
  }
  if (consumerFailure)
  {
    std::rethrow_exception(consumerFailure);
  }
  consumeReady();
}

} // namespace mocap
