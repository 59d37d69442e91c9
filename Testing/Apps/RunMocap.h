// SPDX-License-Identifier: BSD-3-Clause
#ifndef mocap_RunMocap_h
#define mocap_RunMocap_h

#include <string>

namespace mocap
{
namespace test
{
struct RunResult
{
  int ExitCode = -1;
  std::string Out;
  std::string Err;
};

/// Runs the built `mocap` with a shell-quoted argument string; captures stdout and stderr.
RunResult RunMocap(const std::string& arguments);
/// Runs a shell script in which $MOCAP names the built `mocap` (to plant files under the pid
/// a run will have, `...; exec "$MOCAP" ...`); captures stdout and stderr.
RunResult RunScript(const std::string& script);
}
}

#endif
