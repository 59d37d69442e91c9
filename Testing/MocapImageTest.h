// SPDX-License-Identifier: BSD-3-Clause
// What the image tests share: updating a filter that must fail with a given error, and comparing
// an image with the test's baseline (Data/Baseline/<Test>.png, via vtkTesting's -V argument).
#ifndef MocapImageTest_h
#define MocapImageTest_h

#include "vtkAlgorithm.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkTestErrorObserver.h"
#include "vtkTesting.h"

/// Updates `algorithm` (its input set) and returns true when it reported `message` as an error.
inline bool MocapReportsError(vtkAlgorithm* algorithm, const char* message)
{
  vtkNew<vtkTest::ErrorObserver> observer;
  algorithm->AddObserver(vtkCommand::ErrorEvent, observer);
  algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  algorithm->Update();
  return observer->CheckErrorMessage(message) == 0;
}

/// EXIT_SUCCESS when the image `algorithm` makes matches the test's baseline (threshold 10).
inline int MocapCompareWithBaseline(vtkAlgorithm* algorithm, int argc, char* argv[])
{
  vtkNew<vtkTesting> testing;
  for (int i = 0; i < argc; ++i)
  {
    testing->AddArgument(argv[i]);
  }
  return testing->RegressionTest(algorithm, 10.0) == vtkTesting::PASSED ? EXIT_SUCCESS
                                                                        : EXIT_FAILURE;
}

#endif
