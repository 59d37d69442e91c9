// SPDX-License-Identifier: BSD-3-Clause
#include "Core/Skeleton.h"

namespace mocap
{

std::string_view ChannelName(Channel channel)
{
  switch (channel)
  {
    case Channel::XPosition:
      return "Xposition";
    case Channel::YPosition:
      return "Yposition";
    case Channel::ZPosition:
      return "Zposition";
    case Channel::XRotation:
      return "Xrotation";
    case Channel::YRotation:
      return "Yrotation";
    case Channel::ZRotation:
      return "Zrotation";
  }
  return "unknown";
}

int Skeleton::FindJoint(std::string_view name) const
{
  for (int i = 0; i < this->JointCount(); ++i)
  {
    if (this->Joints[i].Name == name)
    {
      return i;
    }
  }
  return -1;
}

int Skeleton::ChannelCount() const
{
  int count = 0;
  for (const Joint& joint : this->Joints)
  {
    count += static_cast<int>(joint.Channels.size());
  }
  return count;
}

std::vector<int> Skeleton::ChannelStarts() const
{
  std::vector<int> starts;
  starts.reserve(this->Joints.size());
  int next = 0;
  for (const Joint& joint : this->Joints)
  {
    starts.push_back(next);
    next += static_cast<int>(joint.Channels.size());
  }
  return starts;
}

std::vector<std::string> Skeleton::JointRoleNames() const
{
  std::vector<std::string> names(this->Joints.size());
  for (int role = 0; role < RoleCount; ++role)
  {
    const int joint = this->Roles[role];
    if (joint >= 0)
    {
      names[joint] +=
        (names[joint].empty() ? "" : ",") + std::string(RoleName(static_cast<Role>(role)));
    }
  }
  return names;
}

std::string Skeleton::JointNameList() const
{
  std::string list;
  for (const Joint& joint : this->Joints)
  {
    list += (list.empty() ? "" : ", ") + joint.Name;
  }
  return list;
}

} // namespace mocap
