// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file OutputFile.h
 * @brief Writes a file under a temporary name and renames it into place on Commit, so a failed
 * or interrupted run never leaves a half-written output behind.
 */
#ifndef mocap_apps_OutputFile_h
#define mocap_apps_OutputFile_h

#include <fstream>
#include <string>

namespace mocap
{
namespace apps
{

class OutputFile
{
public:
  /// Opens `<path>.tmp-<pid>-<n>` for writing (through a symbolic link, beside the link's
  /// target, which Commit replaces); throws CommandError when it cannot.
  explicit OutputFile(const std::string& path);
  /// Removes the temporary file unless Commit succeeded.
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::ostream& Stream() { return this->File; }
  /// Flushes, closes and renames onto the final path; throws CommandError on failure.
  void Commit();

private:
  std::string FinalPath;
  std::string TemporaryPath;
  std::ofstream File;
  bool Committed = false;
};

} // namespace apps
} // namespace mocap

#endif
