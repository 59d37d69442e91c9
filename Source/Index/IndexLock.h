// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file IndexLock.h
 * @brief Advisory locks (flock) that keep concurrent writers of one index from losing each
 * other's documents: `<index>.lock` beside the index, taken exclusively by a writer while it
 * replaces the index and shared by readers while they load it.
 *
 * The lock file stays in place (removing it would let two writers lock two different files).
 * Locks name the index's canonical path, so every spelling of it shares one lock. Writers create
 * the lock file; readers only open it, and go on without a lock where there is none (no writer
 * has run, or a folder they cannot write): the index is only ever replaced by an atomic rename,
 * so what they read is whole either way.
 */
#ifndef mocap_IndexLock_h
#define mocap_IndexLock_h

#include "Core/AtomicOutput.h" // RemoveStaleTemporaries, under the exclusive lock
#include "Core/Diagnostics.h"

#include <string>

namespace mocap
{

enum class IndexLockMode
{
  Shared,
  Exclusive
};

/// Whether a load or save takes the index's lock itself or runs under one the caller holds.
enum class IndexLocking
{
  Take,
  Held
};

class IndexLock
{
public:
  IndexLock() = default;
  ~IndexLock();
  IndexLock(const IndexLock&) = delete;
  IndexLock& operator=(const IndexLock&) = delete;

  /// Blocks until the lock of `indexPath` is held in `mode`. False, with an error, when an
  /// exclusive lock cannot be had (a shared one degrades to none, see above) or the lock file is
  /// not a regular file (a FIFO there would block every open; it is refused at once).
  bool Acquire(const std::string& indexPath, IndexLockMode mode, Diagnostics& diagnostics);
  void Release();
  bool Held() const { return this->Descriptor >= 0; }

  /// The lock file of an index: its canonical path plus ".lock".
  static std::string LockPath(const std::string& indexPath);

private:
  int Descriptor = -1;
};

} // namespace mocap

#endif
