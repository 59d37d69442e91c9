// SPDX-License-Identifier: BSD-3-Clause
// A check for the VTK-driver tests: reports the failed condition and counts it, so one run
// lists every failure; the test returns MocapTestResult().
#ifndef MocapTestCheck_h
#define MocapTestCheck_h

#include <cstdlib>
#include <iostream>

inline int& MocapTestFailures()
{
  static int failures = 0;
  return failures;
}

inline void Check(bool ok, const char* what)
{
  if (!ok)
  {
    std::cerr << "check failed: " << what << "\n";
    ++MocapTestFailures();
  }
}

inline int MocapTestResult()
{
  return MocapTestFailures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

#endif
