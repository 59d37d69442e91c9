// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FrameFiles.h
 * @brief What an animation's folder of PNG frames holds, told apart from VTK (AnimationOutput.h
 * writes them): what the output checks of every command ask of such a folder.
 */
#ifndef mocap_apps_FrameFiles_h
#define mocap_apps_FrameFiles_h

#include <string>

namespace mocap
{
namespace apps
{

/// True for the names of frames (four or more digits, then .png): what a frames folder holds.
inline bool IsAnimationFrameFile(const std::string& name)
{
  const std::size_t digits = name.size() - 4;
  return name.size() >= 8 && name.compare(digits, 4, ".png") == 0 &&
    name.find_first_not_of("0123456789") == digits;
}

} // namespace apps
} // namespace mocap

#endif
