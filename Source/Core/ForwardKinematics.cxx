// SPDX-License-Identifier: BSD-3-Clause
#include "Core/ForwardKinematics.h"

#include "Core/Motion.h"
#include "Core/SineCosine.h"

#include <cmath>

namespace mocap
{
namespace
{
// M := M * R_axis(angle), touching the two columns the elementary rotation mixes.
inline void RightMultiplyRotation(Eigen::Matrix3d& m, int axis, double angle)
{
  double s = 0, c = 1;
  SineCosine(angle, s, c);
  const int i = (axis + 1) % 3;
  const int j = (axis + 2) % 3;
  const Eigen::Vector3d columnI = m.col(i);
  const Eigen::Vector3d columnJ = m.col(j);
  m.col(i) = c * columnI + s * columnJ;
  m.col(j) = c * columnJ - s * columnI;
}

bool RotationAxis(Channel channel, int& axis)
{
  switch (channel)
  {
    case Channel::XRotation:
      axis = 0;
      return true;
    case Channel::YRotation:
      axis = 1;
      return true;
    case Channel::ZRotation:
      axis = 2;
      return true;
    default:
      axis = static_cast<int>(channel);
      return false;
  }
}
}

Eigen::Matrix3d EulerRotation(const std::array<int, 3>& order, const std::array<double, 3>& angles)
{
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  for (int k = 0; k < 3; ++k)
  {
    RightMultiplyRotation(m, order[k], angles[k]);
  }
  return m;
}

ForwardKinematics::ForwardKinematics(const Skeleton& skeleton)
{
  const std::vector<int> starts = skeleton.ChannelStarts();
  this->ValuesPerFrame = skeleton.ChannelCount();
  for (int j = 0; j < skeleton.JointCount(); ++j)
  {
    const Joint& joint = skeleton.Joints[j];
    JointPlan plan;
    plan.Parent = joint.Parent;
    plan.Model = joint.Model;
    plan.Offset = joint.Offset;
    plan.RotationAxes = joint.RotationOrder;
    plan.RotationChannel = { -1, -1, -1 };
    plan.TranslationChannel = { -1, -1, -1 };
    plan.HasRotation = false;
    plan.HasTranslation = false;
    for (int c = 0; c < static_cast<int>(joint.Channels.size()); ++c)
    {
      int axis = 0;
      if (RotationAxis(joint.Channels[c], axis))
      {
        for (int k = 0; k < 3; ++k)
        {
          if (plan.RotationAxes[k] == axis)
          {
            plan.RotationChannel[k] = starts[j] + c;
          }
        }
        plan.HasRotation = true;
      }
      else
      {
        plan.TranslationChannel[axis] = starts[j] + c;
        plan.HasTranslation = true;
      }
    }
    const bool hasAxis = !joint.Axis.isIdentity(1e-15);
    plan.Rootless = plan.Model == JointModel::AsfRoot || plan.Parent < 0;
    const Eigen::Matrix3d parentConstant = plan.Rootless
      ? Eigen::Matrix3d::Identity()
      : this->Plans[static_cast<std::size_t>(plan.Parent)].Constant;
    if (plan.HasRotation)
    {
      plan.Turn = hasAxis ? Eigen::Matrix3d(parentConstant * joint.Axis) : parentConstant;
      plan.Constant =
        hasAxis ? Eigen::Matrix3d(joint.Axis.transpose()) : Eigen::Matrix3d::Identity();
    }
    else
    {
      plan.Turn = Eigen::Matrix3d::Identity();
      plan.Constant = parentConstant;
    }
    plan.Turns = !plan.Turn.isIdentity(0.0);
    plan.ConstantIsIdentity = plan.Constant.isIdentity(0.0);
    plan.ConstantOffset = plan.Constant * plan.Offset;
    this->Plans.push_back(plan);
  }
  this->Evaluated.resize(this->Plans.size());
}

void ForwardKinematics::Compute(
  const double* channelValues, std::size_t frameCount, double* positions)
{
  const std::size_t jointCount = this->Plans.size();
  for (std::size_t frame = 0; frame < frameCount; ++frame)
  {
    const double* values = channelValues + frame * this->ValuesPerFrame;
    double* framePositions = positions + frame * jointCount * 3;
    for (std::size_t j = 0; j < jointCount; ++j)
    {
      const JointPlan& plan = this->Plans[j];
      const bool hasParent = plan.Parent >= 0;
      // S = S(parent) Turn R(channels), the Euler factors applied as column operations in place;
      // zero angles (common in BVH) cost nothing.
      Eigen::Matrix3d& evaluated = this->Evaluated[j];
      if (plan.Rootless)
      {
        evaluated = plan.Turn;
      }
      else if (plan.Turns)
      {
        evaluated = this->Evaluated[plan.Parent] * plan.Turn;
      }
      else
      {
        evaluated = this->Evaluated[plan.Parent];
      }
      if (plan.HasRotation)
      {
        for (int k = 0; k < 3; ++k)
        {
          const int channel = plan.RotationChannel[k];
          if (channel >= 0 && values[channel] != 0.0)
          {
            RightMultiplyRotation(evaluated, plan.RotationAxes[k], values[channel]);
          }
        }
      }

      Eigen::Vector3d translation = plan.Offset;
      if (plan.HasTranslation)
      {
        const bool replaces = plan.Model == JointModel::Bvh;
        for (int axis = 0; axis < 3; ++axis)
        {
          const int channel = plan.TranslationChannel[axis];
          if (channel >= 0)
          {
            translation[axis] = replaces ? values[channel] : translation[axis] + values[channel];
          }
        }
      }

      Eigen::Map<Eigen::Vector3d> position(framePositions + 3 * j);
      switch (plan.Model)
      {
        case JointModel::AsfRoot:
          position = translation;
          break;
        case JointModel::AsfBone:
          // W t = S (K t), K t constant unless channels move the bone.
          position = evaluated *
            (plan.HasTranslation
                ? (plan.ConstantIsIdentity ? translation
                                           : Eigen::Vector3d(plan.Constant * translation))
                : plan.ConstantOffset);
          break;
        case JointModel::Bvh:
          if (hasParent)
          {
            const JointPlan& parent = this->Plans[plan.Parent];
            position = this->Evaluated[plan.Parent] *
              (parent.ConstantIsIdentity ? translation
                                         : Eigen::Vector3d(parent.Constant * translation));
          }
          else
          {
            position = translation;
          }
          break;
      }
      if (hasParent)
      {
        position += Eigen::Map<const Eigen::Vector3d>(framePositions + 3 * plan.Parent);
      }
    }
  }
}

void ComputePositions(Motion& motion)
{
  motion.Positions.assign(
    static_cast<std::size_t>(motion.FrameCount) * motion.JointCount() * 3, 0.0);
  if (motion.FrameCount == 0 || motion.JointCount() == 0)
  {
    return;
  }
  ForwardKinematics kinematics(motion.Skel);
  kinematics.Compute(motion.ChannelValues.data(), motion.FrameCount, motion.Positions.data());
}

} // namespace mocap
