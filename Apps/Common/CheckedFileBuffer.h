// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CheckedFileBuffer.h
 * @brief A stream buffer over a C file that remembers why its first write failed, so that a
 * full disk (or `> /dev/full`) is reported with the system's reason when the output is finished;
 * for a terminal's streams it also escapes control characters (PrintableText.h).
 */
#ifndef mocap_apps_CheckedFileBuffer_h
#define mocap_apps_CheckedFileBuffer_h

#include <cstdio>
#include <streambuf>
#include <string>
#include <vector>

namespace mocap
{
namespace apps
{

class CheckedFileBuffer : public std::streambuf
{
public:
  explicit CheckedFileBuffer(std::FILE* file = nullptr);
  void SetFile(std::FILE* file) { this->File = file; }
  /// Writes control characters other than `kept` as `\xNN` (standard output and error, where
  /// file names from the command line or a folder are printed); files get their bytes as they are.
  void EscapeControlsBut(std::string kept)
  {
    this->KeptControls = std::move(kept);
    this->Escaping = true;
  }
  /// Hands the buffered bytes to the file and flushes it; false when that or any earlier write
  /// failed.
  bool Finish();
  /// errno of the first failed write or flush; 0 when none failed.
  int Error() const { return this->FirstError; }

protected:
  int_type overflow(int_type c) override;
  int sync() override;

private:
  bool Drain();

  std::FILE* File;
  std::vector<char> Bytes;
  bool Escaping = false;
  std::string KeptControls;
  int FirstError = 0;
};

} // namespace apps
} // namespace mocap

#endif
