// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Parallel.h
 * @brief Independent items of work on every core: a loop whose iterations may run in any order
 *   on any thread, and whose caller assembles the results in item order, so that the output is
 *   the serial run's.
 */
#ifndef mocap_Parallel_h
#define mocap_Parallel_h

#include <cstddef>
#include <functional>

namespace mocap
{

/// Threads for `requested` (0: one per hardware thread) and `items` items: at least 1, at most
/// one per item.
std::size_t ThreadCount(int requested, std::size_t items);

/// Runs work(i) once for every i in [0, count) on ThreadCount(threads, count) threads, items
/// taken in order as threads come free. `progress(done, count)` (if set) runs on the calling
/// thread after items finish, in finishing order, and last with done == count. An exception
/// thrown by `work` stops the handing out of items and is rethrown here once the threads are
/// joined. `work` must write only to what item i owns.
void ParallelFor(std::size_t count, int threads, const std::function<void(std::size_t)>& work,
  const std::function<void(std::size_t, std::size_t)>& progress = {});

/// As ParallelFor, and consume(i) on the calling thread for every item, in item order, as soon
/// as it and every item before it are done: a result waits only for those before it, so the
/// results held at once are about the items in flight, not all of them. An exception from
/// `consume` stops the handing out of items and is rethrown once the threads are joined.
void ParallelForInOrder(std::size_t count, int threads,
  const std::function<void(std::size_t)>& work, const std::function<void(std::size_t)>& consume,
  const std::function<void(std::size_t, std::size_t)>& progress = {});

} // namespace mocap

#endif
