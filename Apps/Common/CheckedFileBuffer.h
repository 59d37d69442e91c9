// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CheckedFileBuffer.h
 * @brief A stream buffer over a C file that remembers why its first write failed, so that a
 * full disk (or `> /dev/full`) is reported with the system's reason when the output is finished.
 */
#ifndef mocap_apps_CheckedFileBuffer_h
#define mocap_apps_CheckedFileBuffer_h

#include <cstdio>
#include <streambuf>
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
  int FirstError = 0;
};

} // namespace apps
} // namespace mocap

#endif
