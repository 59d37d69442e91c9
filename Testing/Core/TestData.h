// SPDX-License-Identifier: BSD-3-Clause
// Access to the shared real data (../shared/data) for the core tests.
#ifndef mocap_TestData_h
#define mocap_TestData_h

#include "Core/Motion.h"
#include "Index/IndexBuilder.h"
#include "Index/MotionDatabase.h"

#include <Eigen/Core>

#include <iosfwd>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace mocap
{
namespace test
{
/// Absolute path of a file under the shared data folder.
std::string DataPath(const std::string& relative);

/// Loads a motion through LoadMotion (optionally with an explicit ASF); fails the test on error.
Motion Load(const std::string& relative, const std::string& skeletonRelative = "");
/// The same for a path as given (e.g. an indexed document's).
Motion LoadFile(const std::string& path, const std::string& skeletonPath = "");

/// Positions of a `file,frame,joint,x,y,z` CSV keyed by (frame as written, joint name).
using PositionRows = std::map<std::pair<int, std::string>, Eigen::Vector3d>;
PositionRows ParsePositionCsv(std::istream& in, std::string* header = nullptr);

/// Reference positions of an fkref CSV.
PositionRows ReadFkref(const std::string& csvName);

/// Rows of labels.tsv as column name -> value maps.
std::vector<std::map<std::string, std::string>> ReadLabels();

/// An index of the shared data's folders or files with set A's default groups, built on
/// `threads` threads (0: all); fails the test on error or on a skipped file other than an AMC
/// without its ASF. `report`, when given, receives the build's report.
MotionDatabase IndexOf(const std::vector<std::string>& relativePaths, int threads = 0,
  IndexBuildReport* report = nullptr);

/// IndexOf({"hdm05"}), built once per process and shared by the tests that query it.
const MotionDatabase& Hdm05Database();

/// A fresh empty folder under the system temporary directory, removed when the process ends.
std::string MakeTemporaryFolder(const std::string& name);

/// Every byte of a file; empty when it cannot be read.
std::string FileBytes(const std::string& path);
}
}

#endif
