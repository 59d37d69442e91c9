// SPDX-License-Identifier: BSD-3-Clause
// CMU 07_01 is in the shared data twice: the original ASF/AMC and cgspeed's BVH conversion.
// After pairing joints (a BVH joint sits at the end of the ASF bone whose rest vector equals its
// OFFSET) the two readers must agree within the residuals fkref/README.md states.
#include "TestData.h"

#include <gtest/gtest.h>

namespace mocap
{
namespace
{
struct Pairing
{
  std::vector<std::pair<int, int>> BvhToAsf; // (BVH joint, ASF joint)
};

Pairing PairByRestVector(const Skeleton& bvh, const Skeleton& asf)
{
  Pairing pairing;
  pairing.BvhToAsf.emplace_back(bvh.FindJoint("Hips"), asf.FindJoint("root"));
  for (int j = 0; j < bvh.JointCount(); ++j)
  {
    const Eigen::Vector3d& offset = bvh.Joints[j].Offset;
    if (offset.norm() < 1e-6)
    {
      continue;
    }
    for (int b = 1; b < asf.JointCount(); ++b)
    {
      if ((asf.Joints[b].Offset - offset).norm() < 1e-3)
      {
        pairing.BvhToAsf.emplace_back(j, b);
      }
    }
  }
  return pairing;
}

int Parent(const Skeleton& skeleton, int joint)
{
  return skeleton.Joints[joint].Parent;
}
}

TEST(CrossFormatTest, Cmu0701AsfAmcAgreesWithItsBvhConversion)
{
  const Motion amc = test::Load("cmu-amc/amc/07_01-walk.amc");
  const Motion bvh = test::Load("cmu-bvh/07/07_01.bvh");
  ASSERT_EQ(bvh.FrameCount, amc.FrameCount + 1);
  const Pairing pairing = PairByRestVector(bvh.Skel, amc.Skel);
  // Every ASF bone with a BVH counterpart: 31 bones minus thorax, lwrist, rwrist, and the two
  // hip joints whose BVH joints (LHipJoint) have zero offsets and appear through LeftUpLeg.
  EXPECT_GE(pairing.BvhToAsf.size(), 25u);

  // Positions: hips, legs and spine, upstream of the bones the BVH lacks.
  const std::vector<std::pair<std::string, std::string>> samePoint = { { "Hips", "root" },
    { "LeftUpLeg", "lhipjoint" }, { "LeftLeg", "lfemur" }, { "LeftFoot", "ltibia" },
    { "LeftToeBase", "lfoot" }, { "LeftToeBase_Nub", "ltoes" }, { "RightUpLeg", "rhipjoint" },
    { "RightLeg", "rfemur" }, { "RightFoot", "rtibia" }, { "RightToeBase", "rfoot" },
    { "RightToeBase_Nub", "rtoes" }, { "Spine", "lowerback" }, { "Spine1", "upperback" } };
  double worstPosition = 0;
  for (int k = 1; k < bvh.FrameCount; ++k)
  {
    for (const auto& [bvhName, asfName] : samePoint)
    {
      const int b = bvh.Skel.FindJoint(bvhName);
      const int a = amc.Skel.FindJoint(asfName);
      ASSERT_GE(b, 0);
      ASSERT_GE(a, 0);
      const double error = (bvh.Position(k, b) - amc.Position(k - 1, a)).cwiseAbs().maxCoeff();
      worstPosition = std::max(worstPosition, error);
    }
  }
  EXPECT_LT(worstPosition, 1e-4);

  // World bone vectors everywhere, including neck, head, arms and hands, which the missing
  // thorax and wrist bones shift as a whole.
  double worstVector = 0;
  for (int k = 1; k < bvh.FrameCount; ++k)
  {
    for (const auto& [b, a] : pairing.BvhToAsf)
    {
      if (Parent(bvh.Skel, b) < 0)
      {
        continue;
      }
      const Eigen::Vector3d bvhVector = bvh.Position(k, b) - bvh.Position(k, Parent(bvh.Skel, b));
      const Eigen::Vector3d asfVector =
        amc.Position(k - 1, a) - amc.Position(k - 1, Parent(amc.Skel, a));
      worstVector = std::max(worstVector, (bvhVector - asfVector).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(worstVector, 2.1e-5);
}
}
