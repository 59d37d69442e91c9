// SPDX-License-Identifier: BSD-3-Clause
#include "RunMocap.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace mocap
{
namespace test
{

namespace
{
RunResult RunShell(const std::string& script)
{
  const std::string errPath = "/tmp/mocap-apps-test-" + std::to_string(::getpid()) + ".err";
  const std::string command = "{ " + script + "\n} 2> '" + errPath + "'";
  RunResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe)
  {
    return result;
  }
  char buffer[4096];
  std::size_t count = 0;
  while ((count = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0)
  {
    result.Out.append(buffer, count);
  }
  const int status = ::pclose(pipe);
  result.ExitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(errPath);
  std::stringstream text;
  text << err.rdbuf();
  result.Err = text.str();
  std::remove(errPath.c_str());
  return result;
}
}

RunResult RunMocap(const std::string& arguments)
{
  return RunShell(std::string("'") + MOCAP_EXECUTABLE + "' " + arguments);
}

RunResult RunScript(const std::string& script)
{
  return RunShell(std::string("MOCAP='") + MOCAP_EXECUTABLE + "'; " + script);
}

}
}
