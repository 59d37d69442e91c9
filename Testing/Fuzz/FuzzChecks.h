// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FuzzChecks.h
 * @brief What each fuzz target runs on one input, shared by the libFuzzer entry points
 * (FuzzMain.cxx) and the regression test that replays every seed and every past finding
 * (Testing/Core/FuzzRegressionTest.cxx), so a finding fixed once stays fixed.
 *
 * Each check parses the input and returns "" or the property it broke: a failure without an
 * error message, a success with incomplete output, an index that does not write back to the same
 * bytes. Memory errors, undefined behaviour, hangs and runaway allocation are the sanitizers' and
 * libFuzzer's to catch.
 */
#ifndef mocap_FuzzChecks_h
#define mocap_FuzzChecks_h

#include "Core/InputLimits.h"
#include "Index/MotionDatabase.h"

#include <string>
#include <string_view>

namespace mocap
{
namespace fuzz
{
/// The targets' input limits: the defaults allow 10^8 joint-frames (2.4 GB of positions) for
/// real machines; libFuzzer stops at 2 GB of RSS, so its inputs are held to less.
InputLimits Limits();

/// ASF text, then forward kinematics of the accepted skeleton's rest pose.
std::string CheckAsf(std::string_view input);
/// AMC text over a fixed CMU-like skeleton (root, bones of one to three dofs, one with none).
std::string CheckAmc(std::string_view input);
/// BVH text: hierarchy, motion rows, forward kinematics.
std::string CheckBvh(std::string_view input);
/// A scene through assimp after a mode byte telling the format (0 glb, 1 glTF, 2 Collada, 3
/// FBX, by its two low bits): import, joints, sampling, roles.
std::string CheckScene(std::string_view input);
/// The same without the child process (ReadSceneMemoryInThisProcess), so libFuzzer sees the
/// coverage of our checks after assimp; its findings inside assimp are the child's to contain.
std::string CheckSceneInProcess(std::string_view input);
/// A file-name pattern, a newline, a name: a refused pattern must say why, and on patterns and
/// names of up to 40 characters the match and its captures must be the regular expression's
/// (`(.+?)` per placeholder) that NamePattern replaces.
std::string CheckNamePattern(std::string_view input);
/// An index file after a mode byte: odd passes the rest as it is (header and checksum checks);
/// even first fixes the payload size and seals the checksum, so mutations reach the payload.
std::string CheckIndex(std::string_view input);

/// A motion template's text after a mode byte: odd passes the rest as it is; even first seals it
/// with the right checksum line, so mutations reach the values. A parsed template must write
/// back to text that parses to the same template.
std::string CheckTemplate(std::string_view input);

/// A small real index of hand-made segmentations: two groups (one of two features, in the
/// faithful variant), two documents whose segments are maximal runs. Group 0 has segments
/// {0: code 0, 30: 3, 50: 1} in document 0 (90 frames) and {0: 2} in document 1 (12 frames).
MotionDatabase SeedDatabase();
}
}

#endif
