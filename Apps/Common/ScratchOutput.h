// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ScratchOutput.h
 * @brief An output a VTK writer writes itself (GL2PS, Ogg Theora): to a scratch file with the
 * output's extension inside a private temporary folder beside the output (nobody else can plant
 * a link there), then moved into place through OutputFile, so a failed run leaves nothing
 * half-written and symbolic links are followed as for every output.
 */
#ifndef mocap_apps_ScratchOutput_h
#define mocap_apps_ScratchOutput_h

#include <string>

namespace mocap
{
namespace apps
{

class ScratchOutput
{
public:
  /// Makes the private folder; throws CommandError when it cannot.
  explicit ScratchOutput(std::string path);
  /// Removes the scratch file and its folder.
  ~ScratchOutput();
  ScratchOutput(const ScratchOutput&) = delete;
  ScratchOutput& operator=(const ScratchOutput&) = delete;

  /// Where the writer writes.
  const std::string& Scratch() const { return this->ScratchPath; }
  /// Writes what the writer wrote to the output (temporary name, then renamed); throws
  /// CommandError when the scratch file is missing or empty.
  void Commit(const std::string& what);

private:
  std::string Path;
  std::string Folder;
  std::string ScratchPath;
};

} // namespace apps
} // namespace mocap

#endif
