// SPDX-License-Identifier: BSD-3-Clause
// A Collada writer for tests: assimp 5.2's own Collada and FBX exporters write animations its
// importers cannot read back (assimp issue #2641), so the Collada route of the scene reader is
// checked on files this writes from a BVH reading instead.
#ifndef mocap_ColladaWriter_h
#define mocap_ColladaWriter_h

#include "Core/Motion.h"

#include <string>

namespace mocap
{
namespace test
{
/// Collada 1.4 text of a motion read from BVH (its channel values): one node per joint, named as
/// the joint (end sites `EndSite_<parent>`, as assimp names them), each animated joint with one
/// matrix channel sampled at every frame.
std::string ColladaOfBvhMotion(const Motion& motion);
}
}

#endif
