// SPDX-License-Identifier: BSD-3-Clause
#include "Core/ForwardKinematics.h"

#include "Core/Motion.h"
#include "Core/SineCosine.h"

#include <algorithm>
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
  this->Rotations.resize(this->Plans.size() * 9 * FrameBlock);
  this->Positions.resize(this->Plans.size() * 3 * FrameBlock);
}

namespace
{
constexpr std::size_t Block = ForwardKinematics::FrameBlock;

// Frames of a block side by side: entry e of a 3x3 matrix (column-major) or a vector for the
// block's frames is m[e * Block + b], so every step below is a loop over b the compiler
// vectorizes (SSE2 on any x86-64; no FMA, so every machine computes the same bits).
using BlockVector = double[3 * Block];

// m := m * R_axis(angle) for every frame, from the frames' sines and cosines.
inline void RightMultiplyRotations(
  double* __restrict m, int axis, const double* __restrict sine, const double* __restrict cosine)
{
  double* __restrict columnI = m + 3 * Block * ((axis + 1) % 3);
  double* __restrict columnJ = m + 3 * Block * ((axis + 2) % 3);
  for (std::size_t row = 0; row < 3; ++row)
  {
    for (std::size_t b = 0; b < Block; ++b)
    {
      const double i = columnI[row * Block + b];
      const double j = columnJ[row * Block + b];
      columnI[row * Block + b] = cosine[b] * i + sine[b] * j;
      columnJ[row * Block + b] = cosine[b] * j - sine[b] * i;
    }
  }
}

// out := m * constant, column-major.
inline void MultiplyConstant(
  const double* __restrict m, const Eigen::Matrix3d& constant, double* __restrict out)
{
  for (int column = 0; column < 3; ++column)
  {
    for (int row = 0; row < 3; ++row)
    {
      const double k0 = constant(0, column), k1 = constant(1, column), k2 = constant(2, column);
      double* __restrict target = out + (3 * column + row) * Block;
      const double* __restrict m0 = m + row * Block;
      const double* __restrict m1 = m + (3 + row) * Block;
      const double* __restrict m2 = m + (6 + row) * Block;
      for (std::size_t b = 0; b < Block; ++b)
      {
        target[b] = m0[b] * k0 + m1[b] * k1 + m2[b] * k2;
      }
    }
  }
}

// out := m * v, per frame.
inline void MultiplyVector(
  const double* __restrict m, const double* __restrict v, double* __restrict out)
{
  for (int row = 0; row < 3; ++row)
  {
    for (std::size_t b = 0; b < Block; ++b)
    {
      out[row * Block + b] = m[row * Block + b] * v[b] + m[(3 + row) * Block + b] * v[Block + b] +
        m[(6 + row) * Block + b] * v[2 * Block + b];
    }
  }
}
}

void ForwardKinematics::Compute(
  const double* channelValues, std::size_t frameCount, double* positions)
{
  const std::size_t jointCount = this->Plans.size();
  const std::size_t valuesPerFrame = static_cast<std::size_t>(this->ValuesPerFrame);
  for (std::size_t first = 0; first < frameCount; first += Block)
  {
    const std::size_t frames = std::min(Block, frameCount - first);
    const double* values = channelValues + first * valuesPerFrame;
    if (frames < Block)
    {
      // The last, partial block from a padded copy: every loop keeps its fixed length.
      this->Padded.assign(Block * valuesPerFrame, 0.0);
      std::copy(values, values + frames * valuesPerFrame, this->Padded.begin());
      values = this->Padded.data();
    }
    this->ComputeBlock(values, frames, positions + first * jointCount * 3);
  }
}

void ForwardKinematics::ComputeBlock(const double* values, std::size_t frames, double* positions)
{
  const std::size_t jointCount = this->Plans.size();
  const std::size_t valuesPerFrame = static_cast<std::size_t>(this->ValuesPerFrame);
  double angles[Block], sines[Block], cosines[Block];
  for (std::size_t j = 0; j < jointCount; ++j)
  {
    const JointPlan& plan = this->Plans[j];
    // S = S(parent) Turn R(channels), the Euler factors applied as column operations in place.
    double* evaluated = this->Rotations.data() + j * 9 * Block;
    const double* parentEvaluated =
      plan.Parent >= 0 ? this->Rotations.data() + plan.Parent * 9 * Block : nullptr;
    if (plan.Rootless)
    {
      for (std::size_t e = 0; e < 9 * Block; ++e)
      {
        evaluated[e] = plan.Turn(static_cast<int>(e / Block % 3), static_cast<int>(e / Block / 3));
      }
    }
    else if (plan.Turns)
    {
      MultiplyConstant(parentEvaluated, plan.Turn, evaluated);
    }
    else
    {
      std::copy(parentEvaluated, parentEvaluated + 9 * Block, evaluated);
    }
    for (int k = 0; k < 3 && plan.HasRotation; ++k)
    {
      const int channel = plan.RotationChannel[k];
      if (channel < 0)
      {
        continue;
      }
      bool anyTurn = false;
      for (std::size_t b = 0; b < Block; ++b)
      {
        angles[b] = values[b * valuesPerFrame + static_cast<std::size_t>(channel)];
        anyTurn |= angles[b] != 0.0;
      }
      // Zero angles (common in BVH) cost nothing where a whole block has them.
      if (anyTurn)
      {
        SineCosine(angles, Block, sines, cosines);
        RightMultiplyRotations(evaluated, plan.RotationAxes[k], sines, cosines);
      }
    }

    // The bone vector each frame turns: K t for an ASF bone, K(parent) t for a BVH joint, t for
    // roots; t is the offset, moved (ASF) or replaced (BVH) by translation channels.
    BlockVector bone;
    const JointPlan* turning = plan.Model == JointModel::Bvh && plan.Parent >= 0
      ? &this->Plans[static_cast<std::size_t>(plan.Parent)]
      : plan.Model == JointModel::AsfBone ? &plan
                                          : nullptr;
    const bool constantBone = plan.Model == JointModel::AsfBone && !plan.HasTranslation;
    for (int axis = 0; axis < 3 && constantBone; ++axis)
    {
      std::fill(bone + axis * Block, bone + (axis + 1) * Block, plan.ConstantOffset[axis]);
    }
    for (int axis = 0; axis < 3 && !constantBone; ++axis)
    {
      const int channel = plan.TranslationChannel[axis];
      for (std::size_t b = 0; b < Block; ++b)
      {
        const double moved =
          channel < 0 ? 0.0 : values[b * valuesPerFrame + static_cast<std::size_t>(channel)];
        bone[axis * Block + b] = channel < 0 ? plan.Offset[axis]
          : plan.Model == JointModel::Bvh    ? moved
                                             : plan.Offset[axis] + moved;
      }
    }
    if (turning != nullptr && !turning->ConstantIsIdentity && !constantBone)
    {
      BlockVector constantTimesBone;
      for (int row = 0; row < 3; ++row)
      {
        const Eigen::Matrix3d& constant = turning->Constant;
        for (std::size_t b = 0; b < Block; ++b)
        {
          constantTimesBone[row * Block + b] = constant(row, 0) * bone[b] +
            constant(row, 1) * bone[Block + b] + constant(row, 2) * bone[2 * Block + b];
        }
      }
      std::copy(constantTimesBone, constantTimesBone + 3 * Block, bone);
    }
    double* position = this->Positions.data() + j * 3 * Block;
    if (turning != nullptr)
    {
      MultiplyVector(plan.Model == JointModel::Bvh ? parentEvaluated : evaluated, bone, position);
    }
    else
    {
      std::copy(bone, bone + 3 * Block, position);
    }
    if (plan.Parent >= 0)
    {
      const double* parentPosition = this->Positions.data() + plan.Parent * 3 * Block;
      for (std::size_t e = 0; e < 3 * Block; ++e)
      {
        position[e] += parentPosition[e];
      }
    }
    for (std::size_t b = 0; b < frames; ++b)
    {
      double* out = positions + (b * jointCount + j) * 3;
      out[0] = position[b];
      out[1] = position[Block + b];
      out[2] = position[2 * Block + b];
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
