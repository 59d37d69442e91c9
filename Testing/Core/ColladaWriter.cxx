// SPDX-License-Identifier: BSD-3-Clause
#include "ColladaWriter.h"

#include <Eigen/Geometry>

#include <cstdio>
#include <sstream>

namespace mocap
{
namespace test
{
namespace
{
std::string Escaped(const std::string& text)
{
  std::string out;
  for (char c : text)
  {
    switch (c)
    {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string Number(double value)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.10g", value);
  return text;
}

// The joint's transform in its parent's frame at a frame: BVH translation channels replace the
// offset, rotation channels multiply in their order (ForwardKinematics.h).
Eigen::Matrix4d LocalMatrix(
  const Motion& motion, const std::vector<int>& starts, int joint, int frame)
{
  const Joint& j = motion.Skel.Joints[joint];
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = j.Offset;
  const double* values = motion.ChannelValues.data() +
    static_cast<std::size_t>(frame) * motion.Skel.ChannelCount() + starts[joint];
  for (std::size_t c = 0; c < j.Channels.size(); ++c)
  {
    switch (j.Channels[c])
    {
      case Channel::XPosition:
        translation.x() = values[c];
        break;
      case Channel::YPosition:
        translation.y() = values[c];
        break;
      case Channel::ZPosition:
        translation.z() = values[c];
        break;
      case Channel::XRotation:
        rotation = rotation * Eigen::AngleAxisd(values[c], Eigen::Vector3d::UnitX());
        break;
      case Channel::YRotation:
        rotation = rotation * Eigen::AngleAxisd(values[c], Eigen::Vector3d::UnitY());
        break;
      case Channel::ZRotation:
        rotation = rotation * Eigen::AngleAxisd(values[c], Eigen::Vector3d::UnitZ());
        break;
    }
  }
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
  matrix.block<3, 3>(0, 0) = rotation;
  matrix.block<3, 1>(0, 3) = translation;
  return matrix;
}

// Collada matrices are written row by row.
void WriteMatrix(std::ostream& out, const Eigen::Matrix4d& matrix)
{
  for (int row = 0; row < 4; ++row)
  {
    for (int column = 0; column < 4; ++column)
    {
      out << Number(matrix(row, column)) << ' ';
    }
  }
}

std::string NodeName(const Skeleton& skeleton, int joint)
{
  const Joint& j = skeleton.Joints[joint];
  return j.IsEndSite ? "EndSite_" + skeleton.Joints[j.Parent].Name : j.Name;
}

void WriteNode(std::ostream& out, const Motion& motion, int joint)
{
  // The node's own transform is the BVH rest pose: the offset, unrotated.
  out << "<node id=\"j" << joint << "\" sid=\"j" << joint << "\" name=\""
      << Escaped(NodeName(motion.Skel, joint)) << "\" type=\"JOINT\"><matrix sid=\"transform\">";
  Eigen::Matrix4d rest = Eigen::Matrix4d::Identity();
  rest.block<3, 1>(0, 3) = motion.Skel.Joints[joint].Offset;
  WriteMatrix(out, rest);
  out << "</matrix>\n";
  for (int child = joint + 1; child < motion.JointCount(); ++child)
  {
    if (motion.Skel.Joints[child].Parent == joint)
    {
      WriteNode(out, motion, child);
    }
  }
  out << "</node>\n";
}

void WriteSource(std::ostream& out, const std::string& id, const std::string& arrayType,
  const std::string& values, int count, int stride, const std::string& param,
  const std::string& type)
{
  out << "<source id=\"" << id << "\"><" << arrayType << " id=\"" << id << "-array\" count=\""
      << count * stride << "\">" << values << "</" << arrayType << "><technique_common><accessor "
      << "source=\"#" << id << "-array\" count=\"" << count << "\" stride=\"" << stride
      << "\"><param name=\"" << param << "\" type=\"" << type
      << "\"/></accessor></technique_common></source>\n";
}
}

std::string ColladaOfBvhMotion(const Motion& motion)
{
  const std::vector<int> starts = motion.Skel.ChannelStarts();
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<COLLADA "
         "xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
         "<asset><unit name=\"meter\" meter=\"1\"/><up_axis>Y_UP</up_axis></asset>\n"
         "<library_visual_scenes><visual_scene id=\"scene\" name=\"scene\">\n";
  WriteNode(out, motion, 0);
  out << "</visual_scene></library_visual_scenes>\n<library_animations><animation "
         "id=\"motion\">\n";
  std::string times, interpolations;
  for (int f = 0; f < motion.FrameCount; ++f)
  {
    times += Number(f / motion.FrameRate) + ' ';
    interpolations += "LINEAR ";
  }
  for (int j = 0; j < motion.JointCount(); ++j)
  {
    if (motion.Skel.Joints[j].Channels.empty())
    {
      continue;
    }
    std::ostringstream matrices;
    for (int f = 0; f < motion.FrameCount; ++f)
    {
      WriteMatrix(matrices, LocalMatrix(motion, starts, j, f));
    }
    const std::string id = "a" + std::to_string(j);
    WriteSource(out, id + "-time", "float_array", times, motion.FrameCount, 1, "TIME", "float");
    WriteSource(out, id + "-matrix", "float_array", matrices.str(), motion.FrameCount, 16,
      "TRANSFORM", "float4x4");
    WriteSource(out, id + "-interpolation", "Name_array", interpolations, motion.FrameCount, 1,
      "INTERPOLATION", "name");
    out << "<sampler id=\"" << id << "-sampler\"><input semantic=\"INPUT\" source=\"#" << id
        << "-time\"/><input semantic=\"OUTPUT\" source=\"#" << id
        << "-matrix\"/><input semantic=\"INTERPOLATION\" source=\"#" << id
        << "-interpolation\"/></sampler>\n<channel source=\"#" << id << "-sampler\" target=\"j" << j
        << "/transform\"/>\n";
  }
  out << "</animation></library_animations>\n<scene><instance_visual_scene "
         "url=\"#scene\"/></scene>\n</COLLADA>\n";
  return out.str();
}

} // namespace test
} // namespace mocap
