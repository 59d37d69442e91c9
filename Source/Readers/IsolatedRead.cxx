// SPDX-License-Identifier: BSD-3-Clause
#include "Readers/IsolatedRead.h"

#include "Core/FileText.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <new>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace mocap
{
namespace
{
// The child's answer, in this build's own byte order (parent and child are one program).
class Message
{
public:
  template <typename T>
  void Put(const T& value)
  {
    this->Bytes.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  void PutString(const std::string& text)
  {
    this->Put(static_cast<std::uint64_t>(text.size()));
    this->Bytes += text;
  }
  void PutDoubles(const std::vector<double>& values)
  {
    this->Put(static_cast<std::uint64_t>(values.size()));
    if (!values.empty())
    {
      this->Bytes.append(
        reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double));
    }
  }

  template <typename T>
  bool Get(T& value)
  {
    if (this->Bytes.size() - this->At < sizeof(T))
    {
      return false;
    }
    std::memcpy(&value, this->Bytes.data() + this->At, sizeof(T));
    this->At += sizeof(T);
    return true;
  }
  bool GetString(std::string& text)
  {
    std::uint64_t size = 0;
    if (!this->Get(size) || this->Bytes.size() - this->At < size)
    {
      return false;
    }
    text.assign(this->Bytes, this->At, size);
    this->At += size;
    return true;
  }
  bool GetDoubles(std::vector<double>& values)
  {
    std::uint64_t count = 0;
    if (!this->Get(count) || (this->Bytes.size() - this->At) / sizeof(double) < count)
    {
      return false;
    }
    values.resize(count);
    if (count > 0) // an empty vector's data() may be null, which memcpy must not see
    {
      std::memcpy(values.data(), this->Bytes.data() + this->At, count * sizeof(double));
    }
    this->At += count * sizeof(double);
    return true;
  }

  std::string Bytes;
  std::size_t At = 0;
};

Message Encode(bool ok, const Motion& motion, const Diagnostics& diagnostics)
{
  Message message;
  message.Put(static_cast<std::uint8_t>(ok));
  message.Put(static_cast<std::uint64_t>(diagnostics.Entries().size()));
  for (const Diagnostic& entry : diagnostics.Entries())
  {
    message.Put(static_cast<std::uint8_t>(entry.Level == Severity::Error));
    message.Put(static_cast<std::uint64_t>(entry.Line));
    message.PutString(entry.Path);
    message.PutString(entry.Message);
  }
  message.PutString(motion.Skel.Name);
  message.Put(static_cast<std::uint64_t>(motion.Skel.Joints.size()));
  for (const Joint& joint : motion.Skel.Joints)
  {
    message.PutString(joint.Name);
    message.Put(static_cast<std::int32_t>(joint.Parent));
    message.Put(joint.Offset.x());
    message.Put(joint.Offset.y());
    message.Put(joint.Offset.z());
    message.Put(static_cast<std::uint8_t>(joint.IsEndSite));
  }
  message.Put(motion.FrameRate);
  message.Put(static_cast<std::int32_t>(motion.FrameCount));
  message.PutDoubles(motion.Positions);
  return message;
}

bool Decode(Message& message, Motion& motion, Diagnostics& diagnostics, bool& ok)
{
  std::uint8_t okByte = 0;
  std::uint64_t entries = 0, joints = 0;
  if (!message.Get(okByte) || !message.Get(entries))
  {
    return false;
  }
  for (std::uint64_t e = 0; e < entries; ++e)
  {
    std::uint8_t isError = 0;
    std::uint64_t line = 0;
    std::string path, text;
    if (!message.Get(isError) || !message.Get(line) || !message.GetString(path) ||
      !message.GetString(text))
    {
      return false;
    }
    isError ? diagnostics.Error(path, line, text) : diagnostics.Warning(path, line, text);
  }
  if (!message.GetString(motion.Skel.Name) || !message.Get(joints))
  {
    return false;
  }
  for (std::uint64_t j = 0; j < joints; ++j)
  {
    Joint joint;
    std::int32_t parent = 0;
    std::uint8_t endSite = 0;
    if (!message.GetString(joint.Name) || !message.Get(parent) || !message.Get(joint.Offset.x()) ||
      !message.Get(joint.Offset.y()) || !message.Get(joint.Offset.z()) || !message.Get(endSite))
    {
      return false;
    }
    joint.Parent = parent;
    joint.IsEndSite = endSite != 0;
    motion.Skel.Joints.push_back(std::move(joint));
  }
  std::int32_t frames = 0;
  ok = okByte != 0;
  return message.Get(motion.FrameRate) && message.Get(frames) &&
    message.GetDoubles(motion.Positions) && ((motion.FrameCount = frames), true);
}

}

namespace
{
// Bounds this process's address space to what it maps now plus `bytes` (its inherited mappings,
// an index mapped by the parent or a sanitizer's shadow, count towards RLIMIT_AS too).
void LimitAddressSpace(std::uint64_t bytes)
{
  unsigned long long pages = 0;
  std::FILE* statm = std::fopen("/proc/self/statm", "r");
  if (!statm)
  {
    return;
  }
  const bool known = std::fscanf(statm, "%llu", &pages) == 1;
  std::fclose(statm);
  if (!known)
  {
    return;
  }
  const std::uint64_t mapped = pages * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
  const rlimit limit{ static_cast<rlim_t>(mapped + bytes), static_cast<rlim_t>(mapped + bytes) };
  ::setrlimit(RLIMIT_AS, &limit);
}
}

bool ReadInChildProcess(const std::function<bool(Motion&, Diagnostics&)>& read,
  const std::string& path, const std::string& expected, Motion& motion, Diagnostics& diagnostics,
  double seconds, std::uint64_t memoryBytes, const std::string& secondsLimit)
{
  int channel[2];
  if (::pipe(channel) != 0)
  {
    return read(motion, diagnostics);
  }
  const pid_t child = ::fork();
  if (child < 0)
  {
    ::close(channel[0]);
    ::close(channel[1]);
    return read(motion, diagnostics);
  }
  if (child == 0)
  {
    // A fault ends the child by its own signal, also under a sanitizer that would turn it into a
    // report and an abort.
    ::signal(SIGSEGV, SIG_DFL);
    ::signal(SIGBUS, SIG_DFL);
    ::close(channel[0]);
    if (memoryBytes > 0)
    {
      LimitAddressSpace(memoryBytes);
    }
    // _exit on every path: the parent's buffers, exit handlers and catch blocks are the parent's
    // (an exception unwinding into main would print its output twice and remove its files).
    try
    {
      Motion result;
      Diagnostics report;
      const bool ok = read(result, report);
      ::_exit(WriteAllBytes(channel[1], Encode(ok, result, report).Bytes) ? 0 : 1);
    }
    catch (const std::bad_alloc&)
    {
      Diagnostics report;
      report.Expected(path, 0, expected, "more memory than the reader could have");
      ::_exit(WriteAllBytes(channel[1], Encode(false, Motion(), report).Bytes) ? 0 : 1);
    }
    catch (...)
    {
      ::_exit(1);
    }
  }
  ::close(channel[1]);
  Message message;
  char buffer[1 << 16];
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  bool timedOut = false;
  for (;;)
  {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
      deadline - std::chrono::steady_clock::now());
    pollfd ready = { channel[0], POLLIN, 0 };
    const int polled = left.count() > 0
      ? ::poll(&ready, 1, static_cast<int>(std::min<long long>(left.count(), 1 << 30)))
      : 0;
    if (polled < 0 && errno == EINTR)
    {
      continue;
    }
    if (polled == 0)
    {
      timedOut = true;
      ::kill(child, SIGKILL);
      break;
    }
    const ssize_t got = ::read(channel[0], buffer, sizeof(buffer));
    if (got < 0 && errno == EINTR)
    {
      continue;
    }
    if (got <= 0)
    {
      break;
    }
    message.Bytes.append(buffer, static_cast<std::size_t>(got));
  }
  ::close(channel[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR)
  {
  }
  if (timedOut)
  {
    char limit[32];
    std::snprintf(limit, sizeof(limit), "%g", seconds);
    diagnostics.Expected(path, 0, expected,
      "a reader that did not finish in " + std::string(limit) + " s (raise the limit with " +
        secondsLimit + ")");
    return false;
  }
  if (WIFSIGNALED(status))
  {
    const int signal = WTERMSIG(status);
    const char* name = ::sigabbrev_np(signal);
    diagnostics.Expected(path, 0, expected,
      "a file that crashed the reader (signal " + std::to_string(signal) +
        (name ? std::string(", SIG") + name : std::string()) + ")");
    return false;
  }
  motion = Motion();
  motion.SourcePath = path;
  bool ok = false;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !Decode(message, motion, diagnostics, ok))
  {
    diagnostics.Expected(path, 0, expected, "a reader process that did not answer");
    return false;
  }
  return ok;
}

} // namespace mocap
