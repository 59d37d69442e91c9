// SPDX-License-Identifier: BSD-3-Clause
// The libFuzzer entry point of one target; MOCAP_FUZZ_CHECK names its check (FuzzChecks.h).
#include "FuzzChecks.h"

#include <cstdint>
#include <cstdio>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string problem =
    mocap::fuzz::MOCAP_FUZZ_CHECK(std::string_view(reinterpret_cast<const char*>(data), size));
  if (!problem.empty())
  {
    std::fprintf(stderr, "%s\n", problem.c_str());
    __builtin_trap(); // libFuzzer saves the input as a crash
  }
  return 0;
}
