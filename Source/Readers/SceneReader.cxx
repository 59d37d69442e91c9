// SPDX-License-Identifier: BSD-3-Clause
#include "Readers/SceneReader.h"

#include "Core/FileText.h"
#include "Core/RoleInference.h"
#include "Readers/BvhReader.h"
#include "Readers/IsolatedRead.h"
#include "Readers/SceneFileSystem.h"
#include "Readers/SceneFiles.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

// Debian's libassimp 5.2 is built with ASSIMP_BUILD_DEBUG, so a failed internal assertion on a
// malformed file calls this function, whose default aborts the process (a Collada file with one
// byte inserted does it, found by FuzzScene). Defined here, it takes the library's place (an
// exported function, called through the PLT, is looked up in libMocapCore, loaded first) and
// throws instead: assimp's importers catch std::exception and fail the read with its message.
namespace Assimp
{
void aiAssertViolation(const char* failedExpression, const char* file, int line)
{
  throw std::runtime_error(std::string("assimp's check ") + failedExpression + " failed (" +
    std::filesystem::path(file).filename().string() + ":" + std::to_string(line) + ")");
}
}

namespace mocap
{
namespace
{
using Transform = Eigen::Affine3d;

Eigen::Vector3d ToEigen(const aiVector3D& v)
{
  return { v.x, v.y, v.z };
}

Eigen::Quaterniond ToEigen(const aiQuaternion& q)
{
  return Eigen::Quaterniond(q.w, q.x, q.y, q.z);
}

Transform ToEigen(const aiMatrix4x4& m)
{
  Transform t = Transform::Identity();
  t.matrix() << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, 0, 0, 0, 1;
  return t;
}

// The key value at `tick`, linear between keys and held before the first and after the last.
template <typename Key, typename Value, typename Blend>
Value Sample(const Key* keys, unsigned count, double tick, const Value& fallback, Blend blend)
{
  if (count == 0)
  {
    return fallback;
  }
  const Key* end = keys + count;
  const Key* after =
    std::upper_bound(keys, end, tick, [](double t, const Key& key) { return t < key.mTime; });
  if (after == keys)
  {
    return ToEigen(keys[0].mValue);
  }
  if (after == end)
  {
    return ToEigen(keys[count - 1].mValue);
  }
  const Key& before = after[-1];
  const double span = after->mTime - before.mTime;
  const double factor = span > 0 ? (tick - before.mTime) / span : 0.0;
  return blend(ToEigen(before.mValue), ToEigen(after->mValue), factor);
}

struct SceneJoint
{
  const aiNode* Node = nullptr;
  const aiNodeAnim* Channel = nullptr;
  int Parent = -1;
  /// The node's own transform split as channels replace it: translation, rotation, scaling.
  Eigen::Vector3d Translation;
  Eigen::Quaterniond Rotation;
  Eigen::Vector3d Scaling;
};

Transform LocalTransform(const SceneJoint& joint, double tick)
{
  if (!joint.Channel)
  {
    return ToEigen(joint.Node->mTransformation);
  }
  const aiNodeAnim& channel = *joint.Channel;
  const auto lerp = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b, double f)
  { return Eigen::Vector3d(a + f * (b - a)); };
  const auto slerp = [](const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double f)
  { return a.slerp(f, b); };
  const Eigen::Vector3d translation =
    Sample(channel.mPositionKeys, channel.mNumPositionKeys, tick, joint.Translation, lerp);
  const Eigen::Quaterniond rotation =
    Sample(channel.mRotationKeys, channel.mNumRotationKeys, tick, joint.Rotation, slerp);
  const Eigen::Vector3d scaling =
    Sample(channel.mScalingKeys, channel.mNumScalingKeys, tick, joint.Scaling, lerp);
  Transform t = Transform::Identity();
  t.translate(translation).rotate(rotation.normalized()).scale(scaling);
  return t;
}

const aiAnimation* FirstAnimationWithChannels(const aiScene& scene)
{
  for (unsigned i = 0; i < scene.mNumAnimations; ++i)
  {
    if (scene.mAnimations[i]->mNumChannels > 0)
    {
      return scene.mAnimations[i];
    }
  }
  return nullptr;
}

/// The key times of the channel with most keys (rotation keys, else position keys), in ticks.
std::vector<double> KeyTimes(const aiAnimation& animation)
{
  std::vector<double> times;
  for (unsigned c = 0; c < animation.mNumChannels; ++c)
  {
    const aiNodeAnim& channel = *animation.mChannels[c];
    std::vector<double> own;
    for (unsigned k = 0; k < channel.mNumRotationKeys; ++k)
    {
      own.push_back(channel.mRotationKeys[k].mTime);
    }
    for (unsigned k = 0; own.size() < 2 && k < channel.mNumPositionKeys; ++k)
    {
      own.push_back(channel.mPositionKeys[k].mTime);
    }
    if (own.size() > times.size())
    {
      times = std::move(own);
    }
  }
  return times;
}

/// The median gap between key times, or 0.
double KeyGap(const std::vector<double>& times)
{
  std::vector<double> gaps;
  for (std::size_t k = 1; k < times.size(); ++k)
  {
    if (times[k] > times[k - 1])
    {
      gaps.push_back(times[k] - times[k - 1]);
    }
  }
  if (gaps.empty())
  {
    return 0.0;
  }
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  return gaps[gaps.size() / 2];
}

/// First and last key time over every channel, in ticks.
std::pair<double, double> KeySpan(const aiAnimation& animation)
{
  double first = HUGE_VAL, last = -HUGE_VAL;
  const auto extend = [&](double time)
  {
    first = std::min(first, time);
    last = std::max(last, time);
  };
  for (unsigned c = 0; c < animation.mNumChannels; ++c)
  {
    const aiNodeAnim& channel = *animation.mChannels[c];
    if (channel.mNumPositionKeys)
    {
      extend(channel.mPositionKeys[0].mTime);
      extend(channel.mPositionKeys[channel.mNumPositionKeys - 1].mTime);
    }
    if (channel.mNumRotationKeys)
    {
      extend(channel.mRotationKeys[0].mTime);
      extend(channel.mRotationKeys[channel.mNumRotationKeys - 1].mTime);
    }
  }
  return first <= last ? std::pair{ first, last } : std::pair{ 0.0, 0.0 };
}

// Every key of a channel finite, its times strictly increasing: NaN or repeated times would give
// invented motion, and a NaN reaches integer casts downstream. Empty when the channel is sound.
template <typename Key, typename Finite>
std::string CheckKeys(const Key* keys, unsigned count, const char* kind, Finite finite)
{
  for (unsigned k = 0; k < count; ++k)
  {
    const auto where = [&] { return std::string(kind) + " key " + std::to_string(k); };
    if (!std::isfinite(keys[k].mTime))
    {
      return "finite key times, found " + where() + " at " + QuoteNumber(keys[k].mTime);
    }
    if (k > 0 && !(keys[k].mTime > keys[k - 1].mTime))
    {
      return "key times that increase, found " + where() + " at " + QuoteNumber(keys[k].mTime) +
        " after " + QuoteNumber(keys[k - 1].mTime);
    }
    if (!finite(keys[k].mValue))
    {
      return "finite key values, found " + where() + " (at " + QuoteNumber(keys[k].mTime) +
        ") not finite";
    }
  }
  return "";
}

bool Finite3(const aiVector3D& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool FiniteQuaternion(const aiQuaternion& q)
{
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) &&
    (q.w != 0 || q.x != 0 || q.y != 0 || q.z != 0);
}

bool FiniteMatrix(const aiMatrix4x4& m)
{
  const float* values = &m.a1;
  return std::all_of(values, values + 16, [](float v) { return std::isfinite(v); });
}

/// Empty when every channel of `animation` is sound (CheckKeys) and its tick rate finite;
/// otherwise the "expected ..., found ..." naming the channel.
std::string CheckAnimation(const aiAnimation& animation)
{
  if (!std::isfinite(animation.mTicksPerSecond) || animation.mTicksPerSecond < 0)
  {
    return "a finite tick rate, found " + QuoteNumber(animation.mTicksPerSecond);
  }
  for (unsigned c = 0; c < animation.mNumChannels; ++c)
  {
    const aiNodeAnim& channel = *animation.mChannels[c];
    std::string problem =
      CheckKeys(channel.mPositionKeys, channel.mNumPositionKeys, "position", Finite3);
    problem = problem.empty()
      ? CheckKeys(channel.mRotationKeys, channel.mNumRotationKeys, "rotation", FiniteQuaternion)
      : problem;
    problem = problem.empty()
      ? CheckKeys(channel.mScalingKeys, channel.mNumScalingKeys, "scaling", Finite3)
      : problem;
    if (!problem.empty())
    {
      return problem + " in the channel of node '" + channel.mNodeName.C_Str() + "'";
    }
  }
  return "";
}

class SceneConverter
{
public:
  SceneConverter(const aiScene& scene, const std::string& path, Diagnostics& diagnostics,
    const InputLimits& limits, std::uint64_t fileBytes, int skeletonIndex)
    : Scene(scene)
    , Path(path)
    , Report(diagnostics)
    , Limits(limits)
    , FileBytes(fileBytes)
    , SkeletonIndex(skeletonIndex)
  {
  }

  bool Convert(Motion& motion, double frameRate)
  {
    const aiAnimation* animation = FirstAnimationWithChannels(this->Scene);
    if (!animation)
    {
      this->Report.Expected(this->Path, 0, "a skeletal animation (keyframes on nodes)",
        this->Scene.mNumAnimations ? "animations without node channels" : "no animation");
      return false;
    }
    const std::string keysProblem = CheckAnimation(*animation);
    if (!keysProblem.empty())
    {
      this->Report.Error(this->Path, 0, "expected " + keysProblem);
      return false;
    }
    if (!this->CollectJoints(*animation))
    {
      return false;
    }
    const double ticksPerSecond =
      animation->mTicksPerSecond > 0 ? animation->mTicksPerSecond : 25.0;
    const std::vector<double> keys = KeyTimes(*animation);
    const double gap = KeyGap(keys);
    const double fileRate = gap > 0 ? FrameRateFromFrameTime(gap / ticksPerSecond) : 30.0;
    motion = Motion();
    motion.SourcePath = this->Path;
    motion.FrameRate = frameRate > 0 ? frameRate : fileRate;
    const std::string rateError =
      this->Limits.CheckFrameRate(motion.FrameRate, frameRate > 0 ? "a frame rate" : "a key rate");
    if (!rateError.empty())
    {
      this->Report.Expected(
        this->Path, 0, rateError, "a rate of " + std::to_string(motion.FrameRate) + " Hz");
      return false;
    }
    // At the file's own rate the frames are its keys, at their own times when one channel keys
    // the whole span (key times are often single floats, whose gaps a constant step would drift
    // from; the rate is snapped to a whole number of Hz as for BVH); at another rate, as many
    // frames as fit.
    const auto [first, last] = KeySpan(*animation);
    const bool atKeys =
      frameRate <= 0 && keys.size() >= 2 && keys.front() == first && keys.back() == last;
    const double step = frameRate > 0 || gap <= 0 ? ticksPerSecond / motion.FrameRate : gap;
    const double span =
      atKeys ? static_cast<double>(keys.size()) : std::floor((last - first) / step + 1e-3) + 1;
    // Key times of 1e24 ticks are a file's to claim: held below 1e15 before any integer cast.
    const auto frames =
      static_cast<std::int64_t>(std::isfinite(span) ? std::min(span, 1e15) : 1e15);
    const int joints = static_cast<int>(this->Joints.size());
    // The scene's files together bound the motion's memory, as a text file's bytes do.
    const std::string framesError =
      this->Limits.CheckFrames(frames, joints, InputLimits::FrameBytes(joints, 0), this->FileBytes);
    if (!framesError.empty())
    {
      this->Report.Expected(this->Path, 0, framesError, std::to_string(frames) + " frames");
      return false;
    }
    motion.FrameCount = static_cast<int>(frames);
    motion.Skel = this->MakeSkeleton();
    motion.Positions.resize(3 * static_cast<std::size_t>(motion.FrameCount) * joints);
    std::vector<Transform> global(joints);
    for (int f = 0; f < motion.FrameCount; ++f)
    {
      const double tick = atKeys ? keys[f] : first + f * step;
      double* out = motion.Positions.data() + 3 * static_cast<std::size_t>(f) * joints;
      for (int j = 0; j < joints; ++j)
      {
        const SceneJoint& joint = this->Joints[j];
        global[j] =
          (joint.Parent >= 0 ? global[joint.Parent] : this->Base) * LocalTransform(joint, tick);
        const Eigen::Vector3d position = global[j].translation();
        std::copy(position.data(), position.data() + 3, out + 3 * j);
      }
    }
    // Finite keys can still overflow as transforms compose (floats near 3e38): what the text
    // readers refuse as numbers past 1e15 is refused here as positions.
    for (std::size_t i = 0; i < motion.Positions.size(); ++i)
    {
      if (!(std::abs(motion.Positions[i]) < 1e15))
      {
        const std::size_t frame = i / (3 * static_cast<std::size_t>(joints));
        const int joint = static_cast<int>(i / 3 % static_cast<std::size_t>(joints));
        this->Report.Expected(this->Path, 0, "positions below 1e15 in magnitude",
          QuoteNumber(motion.Positions[i]) + " for joint '" + motion.Skel.Joints[joint].Name +
            "' in frame " + std::to_string(frame));
        return false;
      }
    }
    return true;
  }

private:
  // Joints: animated and skinning nodes, the nodes between them, and the meshless leaves below
  // them, in depth-first order from their common ancestor (parents before children).
  bool CollectJoints(const aiAnimation& animation)
  {
    std::unordered_map<std::string, const aiNodeAnim*> channels;
    for (unsigned c = 0; c < animation.mNumChannels; ++c)
    {
      channels.emplace(animation.mChannels[c]->mNodeName.C_Str(), animation.mChannels[c]);
    }
    std::unordered_set<std::string> bones;
    for (unsigned m = 0; m < this->Scene.mNumMeshes; ++m)
    {
      const aiMesh& mesh = *this->Scene.mMeshes[m];
      for (unsigned b = 0; b < mesh.mNumBones; ++b)
      {
        bones.insert(mesh.mBones[b]->mName.C_Str());
      }
    }
    // Per node: animated, and a joint (animated or skinned).
    std::unordered_map<const aiNode*, bool> animated, joint;
    std::vector<const aiNode*> stack = { this->Scene.mRootNode };
    std::vector<const aiNode*> order;
    while (!stack.empty())
    {
      const aiNode* node = stack.back();
      stack.pop_back();
      order.push_back(node);
      const std::string name = node->mName.C_Str();
      animated[node] = channels.count(name) > 0;
      joint[node] = animated[node] || bones.count(name) > 0;
      for (unsigned c = node->mNumChildren; c-- > 0;)
      {
        stack.push_back(node->mChildren[c]);
      }
    }
    // A node holds joints when it or a descendant is one. The skeleton's root is the deepest node
    // holding every animated node: skinning alone can name nodes above the skeleton (assimp's
    // Collada and BVH importers hang a skeleton mesh on the scene's root).
    std::unordered_map<const aiNode*, int> held, heldAnimated;
    for (auto it = order.rbegin(); it != order.rend(); ++it)
    {
      held[*it] = joint[*it] ? 1 : 0;
      heldAnimated[*it] = animated[*it] ? 1 : 0;
      for (unsigned c = 0; c < (*it)->mNumChildren; ++c)
      {
        held[*it] += held[(*it)->mChildren[c]];
        heldAnimated[*it] += heldAnimated[(*it)->mChildren[c]];
      }
    }
    const int total = heldAnimated[this->Scene.mRootNode];
    if (total == 0)
    {
      this->Report.Expected(this->Path, 0, "animation channels that name nodes of the scene",
        "none of " + std::to_string(animation.mNumChannels) + " channels does");
      return false;
    }
    const auto deepest = [&](const aiNode* node)
    {
      for (bool deeper = true; deeper && !animated[node];)
      {
        deeper = false;
        for (unsigned c = 0; c < node->mNumChildren; ++c)
        {
          if (heldAnimated[node->mChildren[c]] == heldAnimated[node])
          {
            node = node->mChildren[c];
            deeper = true;
            break;
          }
        }
      }
      return node;
    };
    const aiNode* root = deepest(this->Scene.mRootNode);
    // Several characters: their common ancestor is no joint, and two or more of its children
    // hold animated nodes. One is read (SkeletonIndex), never all merged into one skeleton.
    std::vector<const aiNode*> characters;
    for (unsigned c = 0; !joint[root] && c < root->mNumChildren; ++c)
    {
      if (heldAnimated[root->mChildren[c]] > 0)
      {
        characters.push_back(root->mChildren[c]);
      }
    }
    if (!this->ChooseCharacter(characters, heldAnimated, root))
    {
      return false;
    }
    root = deepest(root);
    this->Base = Transform::Identity();
    for (const aiNode* above = root->mParent; above; above = above->mParent)
    {
      this->Base = ToEigen(above->mTransformation) * this->Base;
    }
    std::vector<std::pair<const aiNode*, int>> todo = { { root, -1 } };
    while (!todo.empty())
    {
      const auto [node, parent] = todo.back();
      todo.pop_back();
      const bool endSite = node->mNumChildren == 0 && node->mNumMeshes == 0 && parent >= 0;
      if (held[node] == 0 && !endSite)
      {
        continue;
      }
      if (static_cast<int>(this->Joints.size()) >= this->Limits.MaximumJoints)
      {
        this->Report.Expected(this->Path, 0,
          this->Limits.Describe(this->Limits.MaximumJoints, "joints", InputRanges::Joints),
          "more nodes in the skeleton");
        return false;
      }
      if (!FiniteMatrix(node->mTransformation))
      {
        this->Report.Expected(this->Path, 0, "finite node transforms",
          "the transform of node '" + std::string(node->mName.C_Str()) + "' not finite");
        return false;
      }
      SceneJoint joint;
      joint.Node = node;
      joint.Parent = parent;
      const auto channel = channels.find(node->mName.C_Str());
      joint.Channel = channel == channels.end() ? nullptr : channel->second;
      aiVector3D scaling, position;
      aiQuaternion rotation;
      node->mTransformation.Decompose(scaling, rotation, position);
      joint.Translation = ToEigen(position);
      joint.Rotation = ToEigen(rotation);
      joint.Scaling = ToEigen(scaling);
      this->Joints.push_back(joint);
      const int index = static_cast<int>(this->Joints.size()) - 1;
      for (unsigned c = node->mNumChildren; c-- > 0;)
      {
        todo.push_back({ node->mChildren[c], index });
      }
    }
    return true;
  }

  // With several characters, `root` becomes the chosen one's and a warning names the others;
  // false when SkeletonIndex names none.
  bool ChooseCharacter(const std::vector<const aiNode*>& characters,
    std::unordered_map<const aiNode*, int>& animatedBelow, const aiNode*& root)
  {
    const int count = characters.size() >= 2 ? static_cast<int>(characters.size()) : 1;
    std::string names;
    for (std::size_t c = 0; count > 1 && c < characters.size(); ++c)
    {
      names += (c ? ", " : "") + std::to_string(c) + " '" + characters[c]->mName.C_Str() + "' (" +
        std::to_string(animatedBelow[characters[c]]) + " animated nodes)";
    }
    if (this->SkeletonIndex < 0 || this->SkeletonIndex >= count)
    {
      this->Report.Expected(this->Path, 0,
        "a skeleton index from 0 to " + std::to_string(count - 1),
        std::to_string(this->SkeletonIndex) + " for a scene of " +
          (count > 1 ? std::to_string(count) + " skeletons: " + names : "one skeleton"));
      return false;
    }
    if (count > 1)
    {
      root = characters[this->SkeletonIndex];
      this->Report.Warning(this->Path, 0,
        "the scene holds " + std::to_string(count) + " skeletons (" + names + "); read " +
          std::to_string(this->SkeletonIndex) + " '" + root->mName.C_Str() +
          "' alone (a skeleton index picks another)");
    }
    return true;
  }

  // Names as our BVH reader gives them, offsets from the rest pose in world axes.
  Skeleton MakeSkeleton() const
  {
    Skeleton skeleton;
    skeleton.Name = std::filesystem::path(this->Path).stem().string();
    std::vector<Transform> rest(this->Joints.size());
    for (std::size_t j = 0; j < this->Joints.size(); ++j)
    {
      const SceneJoint& sceneJoint = this->Joints[j];
      rest[j] = (sceneJoint.Parent >= 0 ? rest[sceneJoint.Parent] : this->Base) *
        ToEigen(sceneJoint.Node->mTransformation);
      Joint joint;
      joint.Name = sceneJoint.Node->mName.C_Str();
      joint.Parent = sceneJoint.Parent;
      joint.Offset = rest[j].translation() -
        (joint.Parent >= 0 ? Eigen::Vector3d(rest[joint.Parent].translation())
                           : Eigen::Vector3d::Zero());
      joint.IsEndSite = !sceneJoint.Channel && sceneJoint.Node->mNumChildren == 0;
      const std::string endSitePrefix = "EndSite_";
      if (joint.IsEndSite && joint.Name.rfind(endSitePrefix, 0) == 0)
      {
        joint.Name = joint.Name.substr(endSitePrefix.size()) + "_Nub";
      }
      skeleton.Joints.push_back(std::move(joint));
    }
    return skeleton;
  }

  const aiScene& Scene;
  const std::string& Path;
  Diagnostics& Report;
  const InputLimits& Limits;
  std::uint64_t FileBytes;
  int SkeletonIndex;
  std::vector<SceneJoint> Joints;
  /// The transforms of every node above the skeleton's root.
  Transform Base = Transform::Identity();
};

// The format assimp is told ("glb"), from the file's extension; "" without one.
std::string FormatHint(const std::string& path)
{
  const std::string extension = LowerExtension(path);
  return extension.empty() ? std::string() : extension.substr(1);
}

std::string ExpectedScene(const std::string& path)
{
  return "a scene assimp can read (" + FormatHint(path) + ")";
}

bool ConvertImported(Assimp::Importer& importer, const SceneFileSystem& files, const aiScene* scene,
  const std::string& path, Motion& motion, Diagnostics& diagnostics, double frameRate,
  const InputLimits& limits, int skeletonIndex)
{
  if (files.Refusals().HasErrors())
  {
    diagnostics.Append(files.Refusals());
    return false;
  }
  if (!scene || !scene->mRootNode)
  {
    // A read from memory names its buffer "$$$___magic___$$$.<ext>"; the user's file it is.
    std::string error = importer.GetErrorString();
    const std::string buffer = "$$$___magic___$$$" + LowerExtension(path);
    for (std::size_t at = error.find(buffer); at != std::string::npos; at = error.find(buffer))
    {
      error.replace(at, buffer.size(), path);
    }
    // Out of memory inside assimp: the reader's bound (IsolatedRead.h) said no.
    if (error.find("bad_alloc") != std::string::npos)
    {
      error = "more memory than the reader could have (" +
        std::to_string(limits.ReaderMemoryBytes(files.TotalBytes()) >> 20) +
        " MiB for a scene of " + std::to_string(files.TotalBytes()) + " bytes; raise with " +
        limits.NameOf(InputRanges::Expansion) + ")";
    }
    diagnostics.Expected(path, 0, ExpectedScene(path), error.empty() ? "none" : error);
    return false;
  }
  return SceneConverter(*scene, path, diagnostics, limits, files.TotalBytes(), skeletonIndex)
    .Convert(motion, frameRate);
}

// A GLB header states the file's length (bytes 8-11): a truncated or padded download is told
// as such, at the byte that says so, instead of as an unknown format.
bool CheckGlbLength(const std::string& bytes, const std::string& path, Diagnostics& diagnostics)
{
  if (LowerExtension(path) != ".glb" || bytes.size() < 12 || bytes.compare(0, 4, "glTF") != 0)
  {
    return true;
  }
  std::uint32_t length = 0;
  for (int i = 3; i >= 0; --i)
  {
    length = (length << 8) | static_cast<unsigned char>(bytes[8 + i]);
  }
  if (length == bytes.size())
  {
    return true;
  }
  diagnostics.Error(path, 0,
    "byte 8: expected a GLB of " + std::to_string(length) + " bytes as its header says, found " +
      std::to_string(bytes.size()) + " bytes (a truncated or padded file)");
  return false;
}

void Configure(Assimp::Importer& importer)
{
  // Without pivots, an FBX node is one transform, not a chain of $AssimpFbx$ helper nodes.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
  // Collada nodes by their names (what role inference reads), not their XML ids.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_USE_COLLADA_NAMES, true);
}
}

bool IsSceneFile(const std::string& path)
{
  const std::string extension = LowerExtension(path);
  return extension == ".fbx" || extension == ".glb" || extension == ".gltf" || extension == ".dae";
}

namespace
{
bool ReadSceneMemoryHere(const std::string& bytes, const std::string& path, Motion& motion,
  Diagnostics& diagnostics, double frameRate, const InputLimits& limits, int skeletonIndex)
{
  if (!CheckGlbLength(bytes, path, diagnostics))
  {
    return false;
  }
  Assimp::Importer importer;
  Configure(importer);
  auto* files = new SceneFileSystem(
    path, limits.MaximumFileBytes, bytes.size(), limits.NameOf(InputRanges::FileMiB));
  importer.SetIOHandler(files); // the importer owns it
  const std::string hint = FormatHint(path);
  const aiScene* scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), 0, hint.c_str());
  return ConvertImported(
    importer, *files, scene, path, motion, diagnostics, frameRate, limits, skeletonIndex);
}

// assimp runs in a child process (IsolatedRead.h): it crashes on some malformed files. The
// roles are mapped here, from the skeleton and first frame the read gives back.
// Its memory is bounded by the scene's bytes (`sceneBytes`: the file and, for a .gltf, the files
// it names), as a text file's motion is by its bytes.
bool ReadIsolated(const std::function<bool(Motion&, Diagnostics&)>& read, const std::string& path,
  Motion& motion, Diagnostics& diagnostics, const InputLimits& limits, std::uint64_t sceneBytes,
  bool inChildProcess = SceneReadsInChildProcess())
{
  const bool ok = inChildProcess
    ? ReadInChildProcess(read, path, ExpectedScene(path), motion, diagnostics,
        limits.MaximumSceneSeconds, limits.ReaderMemoryBytes(sceneBytes),
        limits.NameOf(InputRanges::SceneSeconds))
    : read(motion, diagnostics);
  if (ok)
  {
    AssignRoles(motion.Skel, motion.FrameCount > 0 ? motion.Positions.data() : nullptr);
  }
  return ok;
}
}

bool SceneReadsInChildProcess()
{
  return std::getenv("MOCAP_SCENE_IN_PROCESS") == nullptr;
}

bool ReadSceneFile(const std::string& path, Motion& motion, Diagnostics& diagnostics,
  double frameRate, const InputLimits& limits, int skeletonIndex)
{
  std::string bytes;
  if (!ReadFileText(
        path, bytes, diagnostics, limits.MaximumFileBytes, limits.NameOf(InputRanges::FileMiB)))
  {
    return false;
  }
  if (LowerExtension(path) != ".gltf")
  {
    return ReadSceneMemory(bytes, path, motion, diagnostics, frameRate, limits, skeletonIndex);
  }
  // A .gltf names its buffers as files beside it, which only a read from the file system finds.
  const auto read = [&](Motion& result, Diagnostics& report)
  {
    Assimp::Importer importer;
    Configure(importer);
    auto* files =
      new SceneFileSystem(path, limits.MaximumFileBytes, 0, limits.NameOf(InputRanges::FileMiB));
    importer.SetIOHandler(files); // the importer owns it
    const aiScene* scene = importer.ReadFile(path, 0);
    return ConvertImported(
      importer, *files, scene, path, result, report, frameRate, limits, skeletonIndex);
  };
  std::uint64_t sceneBytes = bytes.size();
  for (const std::string& file : SceneDependencies(path, bytes)) // the text read above
  {
    sceneBytes += static_cast<std::uint64_t>(std::max<std::int64_t>(0, StampOf(file).Size));
  }
  return ReadIsolated(read, path, motion, diagnostics, limits, sceneBytes);
}

bool ReadSceneMemory(const std::string& bytes, const std::string& path, Motion& motion,
  Diagnostics& diagnostics, double frameRate, const InputLimits& limits, int skeletonIndex)
{
  const auto read = [&](Motion& result, Diagnostics& report)
  { return ReadSceneMemoryHere(bytes, path, result, report, frameRate, limits, skeletonIndex); };
  return ReadIsolated(read, path, motion, diagnostics, limits, bytes.size());
}

bool ReadSceneMemoryInThisProcess(const std::string& bytes, const std::string& path, Motion& motion,
  Diagnostics& diagnostics, double frameRate, const InputLimits& limits)
{
  const auto read = [&](Motion& result, Diagnostics& report)
  { return ReadSceneMemoryHere(bytes, path, result, report, frameRate, limits, 0); };
  return ReadIsolated(read, path, motion, diagnostics, limits, bytes.size(), false);
}

} // namespace mocap
