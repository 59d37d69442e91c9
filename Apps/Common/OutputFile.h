// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file OutputFile.h
 * @brief A command's output file as a stream: written through the core's AtomicFile (an
 * exclusive temporary beside the target, checked against the command's inputs, renamed into
 * place on Commit), so a failed or interrupted run never leaves a half-written output behind.
 */
#ifndef mocap_apps_OutputFile_h
#define mocap_apps_OutputFile_h

#include "Common/CheckedFileBuffer.h"
#include "Core/AtomicOutput.h"

#include <ostream>
#include <string>

namespace mocap
{
namespace apps
{

class OutputFile
{
public:
  /// Creates the temporary of `path` (through a symbolic link, beside the link's target, which
  /// Commit replaces); throws CommandError when it cannot or `path` names an input.
  explicit OutputFile(const std::string& path);
  /// Removes the temporary file unless Commit succeeded.
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::ostream& Stream() { return this->Out; }
  /// Flushes, closes and renames onto the final path; throws CommandError naming the path and
  /// the system's reason when any write, the flush or the close failed.
  void Commit();

private:
  AtomicFile File;
  CheckedFileBuffer Bytes;
  std::ostream Out;
};

} // namespace apps
} // namespace mocap

#endif
