// SPDX-License-Identifier: BSD-3-Clause
#include "Core/RoleInference.h"

#include "Core/JointNames.h"
#include "Core/Motion.h"
#include "Core/Skeleton.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace mocap
{
namespace
{
using Vector = Eigen::Vector3d;

/// The hierarchy and rest pose of a skeleton, with what each name says.
class SkeletonShape
{
public:
  SkeletonShape(const Skeleton& skeleton, const double* pose)
    : Skel(skeleton)
    , ChildStart(skeleton.Joints.size() + 1, 0)
    , Rest(skeleton.Joints.size(), Vector::Zero())
    , Reach(skeleton.Joints.size(), 0.0)
    , Size(skeleton.Joints.size(), 1)
    , Depth(skeleton.Joints.size(), 0)
  {
    this->Names.reserve(skeleton.Joints.size());
    for (int j = 0; j < skeleton.JointCount(); ++j)
    {
      const Joint& joint = skeleton.Joints[j];
      // ASF points are bone ends, so a bone's name describes its far end, not the joint it starts
      // at: names are read for BVH-style skeletons only; ASF goes by topology.
      this->Names.push_back(
        skeleton.IsAcclaim ? JointNameMeaning() : ReadJointName(skeleton.Joints[j].Name));
      if (joint.Parent >= 0)
      {
        ++this->ChildStart[joint.Parent + 1];
        this->Rest[j] = this->Rest[joint.Parent] + joint.Offset;
        this->Depth[j] = this->Depth[joint.Parent] + 1;
      }
      else
      {
        this->Rest[j] = joint.Offset;
      }
    }
    // Children as one array, each joint's in a run (no allocation per joint).
    for (std::size_t j = 1; j < this->ChildStart.size(); ++j)
    {
      this->ChildStart[j] += this->ChildStart[j - 1];
    }
    this->ChildList.resize(skeleton.Joints.size());
    std::vector<int> filled(this->ChildStart.begin(), this->ChildStart.end() - 1);
    for (int j = 0; j < skeleton.JointCount(); ++j)
    {
      if (skeleton.Joints[j].Parent >= 0)
      {
        this->ChildList[filled[skeleton.Joints[j].Parent]++] = j;
      }
    }
    this->Pose = this->Rest;
    for (int j = 0; pose && j < skeleton.JointCount(); ++j)
    {
      this->Pose[j] = Vector(pose[3 * j], pose[3 * j + 1], pose[3 * j + 2]);
    }
    for (int j = skeleton.JointCount() - 1; j >= 0; --j)
    {
      for (int child : this->Children(j))
      {
        this->Reach[j] = std::max(this->Reach[j], this->Length(j, child) + this->Reach[child]);
        this->Size[j] += this->Size[child];
      }
    }
  }

  double Length(int a, int b) const { return (this->Rest[a] - this->Rest[b]).norm(); }
  const std::string& Name(int joint) const { return this->Skel.Joints[joint].Name; }
  int Parent(int joint) const { return this->Skel.Joints[joint].Parent; }
  int JointCount() const { return this->Skel.JointCount(); }

  /// True when `ancestor` is `joint` or above it.
  bool Contains(int ancestor, int joint) const
  {
    for (; joint >= 0; joint = this->Parent(joint))
    {
      if (joint == ancestor)
      {
        return true;
      }
    }
    return false;
  }

  int CommonAncestor(int a, int b) const
  {
    for (; a >= 0; a = this->Parent(a))
    {
      if (this->Contains(a, b))
      {
        return a;
      }
    }
    return -1;
  }

  /// The child that continues the limb or spine: the one reaching farthest, twist helpers last.
  int MainChild(int joint) const
  {
    int best = -1;
    double bestReach = -1;
    for (const bool allowTwist : { false, true })
    {
      for (int child : this->Children(joint))
      {
        const double reach = this->Length(joint, child) + this->Reach[child];
        if ((allowTwist || this->Names[child].Part != BodyPart::Twist) && reach > bestReach)
        {
          best = child;
          bestReach = reach;
        }
      }
      if (best >= 0)
      {
        break;
      }
    }
    return best;
  }

  /// The joint and its main children down to an end.
  std::vector<int> Chain(int start) const
  {
    std::vector<int> chain;
    for (int joint = start; joint >= 0; joint = this->MainChild(joint))
    {
      chain.push_back(joint);
    }
    return chain;
  }

  /// The end (a joint without children) below `joint` farthest from it in the rest pose, or -1.
  int FarthestEnd(int joint) const
  {
    // Parents precede children, so one pass forward marks the subtree.
    int best = -1;
    double bestDistance = -1;
    this->InSubtree.assign(this->Rest.size(), 0);
    this->InSubtree[joint] = 1;
    for (int next = joint + 1; next < this->JointCount(); ++next)
    {
      const int parent = this->Parent(next);
      this->InSubtree[next] = parent >= 0 && this->InSubtree[parent];
      if (this->InSubtree[next] && this->Children(next).empty() &&
        this->Length(joint, next) > bestDistance)
      {
        best = next;
        bestDistance = this->Length(joint, next);
      }
    }
    return best;
  }

  /// A joint's children, a run of one shared array.
  struct ChildRange
  {
    const int* First;
    const int* Last;
    const int* begin() const { return this->First; }
    const int* end() const { return this->Last; }
    bool empty() const { return this->First == this->Last; }
    std::size_t size() const { return static_cast<std::size_t>(this->Last - this->First); }
    int operator[](std::size_t i) const { return this->First[i]; }
  };

  ChildRange Children(int joint) const
  {
    return { this->ChildList.data() + this->ChildStart[joint],
      this->ChildList.data() + this->ChildStart[joint + 1] };
  }

  /// The child of `branch` on the way to `joint` (a descendant of it).
  int BranchChild(int branch, int joint) const
  {
    while (joint >= 0 && this->Parent(joint) != branch)
    {
      joint = this->Parent(joint);
    }
    return joint;
  }

  const Skeleton& Skel;
  std::vector<int> ChildStart;
  std::vector<int> ChildList;
  mutable std::vector<char> InSubtree;
  /// Rest pose (offsets summed) for lengths; Pose, a posed frame when given, for directions.
  std::vector<Vector> Rest;
  std::vector<Vector> Pose;
  /// Longest rest-pose path from the joint down to an end.
  std::vector<double> Reach;
  /// Joints in the subtree, the joint included.
  std::vector<int> Size;
  std::vector<int> Depth;
  std::vector<JointNameMeaning> Names;
};

/// A joint from which two like chains branch: legs at the pelvis, arms at the shoulder girdle
/// (and fingers at the hands, which lie deeper).
struct LimbPair
{
  int Branch = -1;
  std::array<int, 2> Starts = { -1, -1 };
};

std::vector<LimbPair> FindLimbPairs(const SkeletonShape& shape)
{
  std::vector<LimbPair> pairs;
  for (int j = 0; j < shape.JointCount(); ++j)
  {
    const SkeletonShape::ChildRange children = shape.Children(j);
    for (std::size_t a = 0; a < children.size(); ++a)
    {
      for (std::size_t b = a + 1; b < children.size(); ++b)
      {
        const int first = children[a], second = children[b];
        const double reachA = shape.Length(j, first) + shape.Reach[first];
        const double reachB = shape.Length(j, second) + shape.Reach[second];
        if (shape.Size[first] == shape.Size[second] && shape.Size[first] >= 3 &&
          std::min(reachA, reachB) >= 0.75 * std::max(reachA, reachB))
        {
          pairs.push_back({ j, { first, second } });
          a = b = children.size(); // one pair per joint
        }
      }
    }
  }
  return pairs;
}

/// The joints named as `part` that no other joint of their limb (above or below) shares the part
/// with: `leg_joint_L_1 ... _5` all read "leg" and so name no knee.
std::vector<int> UniqueNamedJoints(const SkeletonShape& shape, BodyPart part)
{
  std::vector<int> named;
  for (int j = 0; j < shape.JointCount(); ++j)
  {
    if (shape.Names[j].Part == part)
    {
      named.push_back(j);
    }
  }
  std::vector<int> unique;
  for (int j : named)
  {
    const bool alone = std::none_of(named.begin(), named.end(),
      [&](int other)
      { return other != j && (shape.Contains(other, j) || shape.Contains(j, other)); });
    if (alone)
    {
      unique.push_back(j);
    }
  }
  return unique;
}

/// On a leg from the pelvis to the toes, the joint between the two consecutive bones that are
/// longest together (thigh and shin), or -1.
int MiddleOfLongestBones(const SkeletonShape& shape, const std::vector<int>& chain)
{
  int best = -1;
  double bestLength = 0;
  for (std::size_t i = 0; i + 2 < chain.size(); ++i)
  {
    const double length =
      shape.Length(chain[i], chain[i + 1]) + shape.Length(chain[i + 1], chain[i + 2]);
    if (length > bestLength)
    {
      best = chain[i + 1];
      bestLength = length;
    }
  }
  return best;
}

/// On an arm from the girdle to the fingertips, the elbow: the first joint between two bones of
/// human proportions: the upper arm at least half a thigh long, the forearm at least 0.3 thighs
/// (ASF splits it into radius and wrist) and 0.55 to 1.1 times the upper arm,
/// and not ending at an end site (BVH end sites are tips, never wrists). Sums of consecutive bones
/// do not do here: CMU's clavicle is as long as its forearm, Poser's hand as long as its forearm,
/// and HDM05's clavicle is 0.8 upper arms long, so the forearm bound is what rules it out.
int ElbowOfArm(const SkeletonShape& shape, const std::vector<int>& chain, double thigh)
{
  for (std::size_t i = 0; i + 2 < chain.size(); ++i)
  {
    const double upper = shape.Length(chain[i], chain[i + 1]);
    const double fore = shape.Length(chain[i + 1], chain[i + 2]);
    if (upper >= 0.5 * thigh && fore >= 0.3 * thigh && fore >= 0.55 * upper &&
      fore <= 1.1 * upper && !shape.Skel.Joints[chain[i + 2]].IsEndSite)
    {
      return chain[i + 1];
    }
  }
  return MiddleOfLongestBones(shape, chain);
}

/// The knees or the elbows, one per limb, still unsided.
struct AnchorPair
{
  std::array<int, 2> Joints = { -1, -1 };
  bool ByName = false;
  std::string Why;

  bool Found() const { return this->Joints[0] >= 0 && this->Joints[1] >= 0; }
};

std::string Article(const std::string& word)
{
  return word.find_first_of("aeiou") == 0 ? "an " : "a ";
}

/// Knees (thigh == 0) or elbows (thigh: the thigh's length, for the arm's proportions).
AnchorPair FindAnchors(const SkeletonShape& shape, BodyPart part,
  const std::vector<LimbPair>& pairs, const std::vector<int>& excluded, double thigh)
{
  AnchorPair anchors;
  const std::vector<int> named = UniqueNamedJoints(shape, part);
  const std::string partName(BodyPartName(part));
  if (named.size() == 2)
  {
    anchors.Joints = { named[0], named[1] };
    anchors.ByName = true;
    anchors.Why = "named as " + Article(partName) + partName;
    return anchors;
  }
  // The shallowest pair of like chains outside the other limbs: legs branch at the pelvis, nearer
  // the root than the arms at the girdle.
  const LimbPair* best = nullptr;
  for (const LimbPair& pair : pairs)
  {
    const bool outside = std::none_of(excluded.begin(), excluded.end(),
      [&](int joint) { return joint >= 0 && shape.Contains(joint, pair.Branch); });
    if (outside && (!best || shape.Depth[pair.Branch] < shape.Depth[best->Branch]))
    {
      best = &pair;
    }
  }
  if (!best)
  {
    std::string candidates;
    for (int joint : named)
    {
      candidates += (candidates.empty() ? "" : ", ") + shape.Name(joint);
    }
    anchors.Why = (named.empty() ? "no joint named as " + Article(partName) + partName
                                 : "joints named as " + Article(partName) + partName + " (" +
                        candidates + ") are not one per limb") +
      ", and no pair of like limbs branches from one joint";
    return anchors;
  }
  for (int side = 0; side < 2; ++side)
  {
    std::vector<int> chain = shape.Chain(best->Starts[side]);
    chain.insert(chain.begin(), best->Branch);
    anchors.Joints[side] =
      thigh > 0 ? ElbowOfArm(shape, chain, thigh) : MiddleOfLongestBones(shape, chain);
  }
  anchors.Why = std::string(thigh > 0 ? "first joint between bones of arm proportions"
                                      : "between the two longest bones") +
    " of the limbs branching at " + shape.Name(best->Branch) + " (topology)";
  return anchors;
}

/// The side a limb's names give, from the anchor up to the branch.
BodySide NamedSide(const SkeletonShape& shape, int anchor, int branch)
{
  for (int joint = anchor; joint >= 0 && joint != branch; joint = shape.Parent(joint))
  {
    if (shape.Names[joint].Side != BodySide::None)
    {
      return shape.Names[joint].Side;
    }
  }
  return BodySide::None;
}

class Inference
{
public:
  Inference(const Skeleton& skeleton, const double* pose)
    : Shape(skeleton, pose)
  {
    this->Result.Roles.fill(-1);
  }

  /// Fills Result.
  void Run()
  {
    const std::vector<LimbPair> pairs = FindLimbPairs(this->Shape);
    const AnchorPair knees = FindAnchors(this->Shape, BodyPart::Knee, pairs, {}, 0.0);
    if (!knees.Found())
    {
      return this->Fail("no knees: " + knees.Why);
    }
    const int root = this->Shape.CommonAncestor(knees.Joints[0], knees.Joints[1]);
    const std::array<int, 2> hips = { this->Shape.Parent(knees.Joints[0]),
      this->Shape.Parent(knees.Joints[1]) };
    // Arms branch above the legs' own branch and outside them.
    std::vector<LimbPair> above;
    std::copy_if(pairs.begin(), pairs.end(), std::back_inserter(above),
      [&](const LimbPair& pair) { return pair.Branch != root; });
    const double thigh = 0.5 *
      (this->Shape.Length(hips[0], knees.Joints[0]) + this->Shape.Length(hips[1], knees.Joints[1]));
    const AnchorPair elbows =
      FindAnchors(this->Shape, BodyPart::Elbow, above, { hips[0], hips[1] }, thigh);
    if (!elbows.Found())
    {
      return this->Fail("no elbows: " + elbows.Why);
    }
    this->Result.Method = knees.ByName && elbows.ByName ? "names"
      : !knees.ByName && !elbows.ByName                 ? "topology"
                                                        : "names, topology";
    const int girdle = this->Shape.CommonAncestor(elbows.Joints[0], elbows.Joints[1]);
    if (root < 0 || girdle < 0 || root == knees.Joints[0] || root == knees.Joints[1] ||
      girdle == elbows.Joints[0] || girdle == elbows.Joints[1])
    {
      return this->Fail("the knees and elbows found do not branch like two legs and two arms");
    }
    this->Set(Role::Root, root, "where the legs branch (common ancestor of the knees)");
    const std::array<int, 4> limbs = { this->Shape.BranchChild(root, knees.Joints[0]),
      this->Shape.BranchChild(root, knees.Joints[1]),
      this->Shape.BranchChild(girdle, elbows.Joints[0]),
      this->Shape.BranchChild(girdle, elbows.Joints[1]) };
    const int neck = this->MapNeck(root, girdle, limbs);
    this->MapSpine(root, neck);
    this->MapHead(neck);

    const Vector left = this->LeftDirection(knees.Joints, root, girdle);
    std::string sideWhy;
    const std::array<int, 2> legSides = this->Sides(knees.Joints, root, left, sideWhy);
    if (legSides[0] < 0)
    {
      return this->Fail("legs not told left from right: " + sideWhy);
    }
    for (int i = 0; i < 2; ++i)
    {
      this->MapLeg(legSides[i] == 0, knees.Joints[i], knees.Why + ", " + sideWhy);
    }
    const std::array<int, 2> armSides = this->Sides(elbows.Joints, girdle, left, sideWhy);
    if (armSides[0] < 0)
    {
      return this->Fail("arms not told left from right: " + sideWhy);
    }
    for (int i = 0; i < 2; ++i)
    {
      this->MapArm(armSides[i] == 0, elbows.Joints[i], girdle, elbows.Why + ", " + sideWhy);
    }
  }

  RoleInference Result;

private:
  void Set(Role role, int joint, std::string why)
  {
    this->Result.Roles[static_cast<int>(role)] = joint;
    this->Result.Rules[static_cast<int>(role)] = std::move(why);
  }

  void Fail(const std::string& why)
  {
    this->Result.Roles.fill(-1);
    this->Result.Rules.fill(why);
    this->Result.Method = "none";
  }

  /// Left in the pose: up from the pelvis to the girdle, forward along the feet, left = up x
  /// forward; zero when the rig has no feet to tell forward.
  Vector LeftDirection(const std::array<int, 2>& knees, int root, int girdle) const
  {
    const Vector up = (this->Shape.Pose[girdle] - this->Shape.Pose[root]).normalized();
    Vector forward = Vector::Zero();
    for (int knee : knees)
    {
      const int ankle = this->Shape.MainChild(knee);
      const int toes = ankle >= 0 ? this->Shape.FarthestEnd(ankle) : -1;
      if (toes >= 0)
      {
        forward += this->Shape.Pose[toes] - this->Shape.Pose[ankle];
      }
    }
    forward -= forward.dot(up) * up;
    return forward.norm() < 1e-9 ? Vector::Zero() : Vector(up.cross(forward.normalized()));
  }

  /// For each of two limbs, 0 when it is the left one and 1 when right, or -1 (with `why`).
  std::array<int, 2> Sides(
    const std::array<int, 2>& anchors, int branch, const Vector& left, std::string& why) const
  {
    const BodySide first = NamedSide(this->Shape, anchors[0], branch);
    const BodySide second = NamedSide(this->Shape, anchors[1], branch);
    if (first != BodySide::None && second != BodySide::None && first != second)
    {
      why = "side by name";
      return { first == BodySide::Left ? 0 : 1, first == BodySide::Left ? 1 : 0 };
    }
    if (left.isZero())
    {
      why = "no side in the names and no feet to tell forward in the pose";
      return { -1, -1 };
    }
    const double offset = (this->Shape.Pose[this->Shape.Parent(anchors[0])] -
      this->Shape.Pose[this->Shape.Parent(anchors[1])])
                            .dot(left);
    why = "side by pose (left = up x the feet's direction)";
    return offset >= 0 ? std::array<int, 2>{ 0, 1 } : std::array<int, 2>{ 1, 0 };
  }

  void MapLeg(bool left, int knee, const std::string& why)
  {
    const std::string side = left ? "l" : "r";
    this->Set(left ? Role::LKnee : Role::RKnee, knee, why);
    this->Set(
      left ? Role::LHip : Role::RHip, this->Shape.Parent(knee), "parent of " + side + "knee");
    this->MapLimbEnd(left ? Role::LAnkle : Role::RAnkle, left ? Role::LToes : Role::RToes, knee,
      side + "knee", side + "ankle", "foot");
  }

  void MapArm(bool left, int elbow, int girdle, const std::string& why)
  {
    const int shoulder = this->Shape.Parent(elbow);
    const std::string side = left ? "l" : "r";
    this->Set(left ? Role::LElbow : Role::RElbow, elbow, why);
    this->Set(left ? Role::LShoulder : Role::RShoulder, shoulder, "parent of " + side + "elbow");
    this->Set(left ? Role::LClavicle : Role::RClavicle,
      shoulder == girdle ? girdle : this->Shape.Parent(shoulder), "parent of " + side + "shoulder");
    this->MapLimbEnd(left ? Role::LWrist : Role::RWrist, left ? Role::LFingers : Role::RFingers,
      elbow, side + "elbow", side + "wrist", "hand");
  }

  /// The joint after the knee or elbow (ankle, wrist), and the end farthest below it (toes,
  /// fingers), which stands in for itself when the rig has no foot or hand.
  void MapLimbEnd(Role next, Role tip, int anchor, const std::string& anchorName,
    const std::string& nextName, const std::string& part)
  {
    const int joint = this->Shape.MainChild(anchor);
    if (joint < 0)
    {
      this->Set(next, -1, "no joint below " + anchorName);
      this->Set(tip, -1, "no joint below " + anchorName);
      return;
    }
    const int end = this->Shape.FarthestEnd(joint);
    this->Set(next, joint, "next joint down from " + anchorName);
    this->Set(tip, end >= 0 ? end : joint,
      end >= 0 ? "farthest end below " + nextName
               : "stand-in: " + nextName + " (the rig has no " + part + ")");
  }

  /// The topmost joint named as a neck outside the limbs, else the girdle's branch toward the head.
  int MapNeck(int root, int girdle, const std::array<int, 4>& limbs)
  {
    const auto inLimb = [&](int joint)
    {
      return std::any_of(
        limbs.begin(), limbs.end(), [&](int limb) { return this->Shape.Contains(limb, joint); });
    };
    int neck = -1;
    for (int j = 0; j < this->Shape.JointCount(); ++j)
    {
      if (this->Shape.Names[j].Part == BodyPart::Neck && j != root &&
        this->Shape.Contains(root, j) && !inLimb(j) &&
        (neck < 0 || this->Shape.Depth[j] < this->Shape.Depth[neck]))
      {
        neck = j;
      }
    }
    if (neck >= 0)
    {
      this->Set(Role::Neck, neck, "named as a neck");
      return neck;
    }
    double bestReach = -1;
    for (int child : this->Shape.Children(girdle))
    {
      const double reach = this->Shape.Length(girdle, child) + this->Shape.Reach[child];
      if (!inLimb(child) && reach > bestReach)
      {
        neck = child;
        bestReach = reach;
      }
    }
    if (neck < 0)
    {
      this->Set(Role::Neck, girdle, "where the arms branch (no joint above it)");
      return girdle;
    }
    this->Set(Role::Neck, neck, "branch toward the head where the arms branch (topology)");
    return neck;
  }

  void MapHead(int neck)
  {
    int head = -1;
    for (int j = 0; j < this->Shape.JointCount(); ++j)
    {
      if (this->Shape.Names[j].Part == BodyPart::Head && j != neck &&
        this->Shape.Contains(neck, j) &&
        (head < 0 || this->Shape.Depth[j] < this->Shape.Depth[head]))
      {
        head = j;
      }
    }
    if (head >= 0)
    {
      this->Set(Role::Head, head, "named as a head");
    }
    else
    {
      // The last joint up the neck that is not an end site: BVH end sites mark the top of the
      // head. A neck that is itself an end site is its own head.
      head = neck;
      for (int joint : this->Shape.Chain(neck))
      {
        if (!this->Shape.Skel.Joints[joint].IsEndSite)
        {
          head = joint;
        }
      }
      this->Set(Role::Head, head, "last joint up from the neck (topology)");
    }
    const int top = this->Shape.FarthestEnd(head);
    this->Set(Role::HeadTop, top >= 0 ? top : head,
      top >= 0 ? "farthest end above head" : "stand-in: head (nothing above it)");
  }

  /// Belly and chest: the spine joints nearest a third and two thirds of the way to the neck.
  void MapSpine(int root, int neck)
  {
    std::vector<int> spine;
    for (int joint = this->Shape.Parent(neck); joint >= 0 && joint != root;
         joint = this->Shape.Parent(joint))
    {
      spine.insert(spine.begin(), joint);
    }
    if (spine.empty())
    {
      this->Set(Role::Belly, root, "stand-in: root (no joint between root and neck)");
      this->Set(Role::Chest, root, "stand-in: root (no joint between root and neck)");
      return;
    }
    std::vector<double> along;
    double length = 0;
    int previous = root;
    for (int joint : spine)
    {
      length += this->Shape.Length(previous, joint);
      along.push_back(length);
      previous = joint;
    }
    length += this->Shape.Length(previous, neck);
    // Belly below chest whenever the spine has two joints or more.
    const auto nearest = [&](double fraction, std::size_t from, std::size_t end)
    {
      std::size_t best = from;
      for (std::size_t i = from; i < end; ++i)
      {
        if (std::abs(along[i] - fraction * length) < std::abs(along[best] - fraction * length))
        {
          best = i;
        }
      }
      return best;
    };
    const std::size_t last = spine.size() - 1;
    const std::size_t belly = nearest(1.0 / 3.0, 0, std::max<std::size_t>(last, 1));
    const std::size_t chest = nearest(2.0 / 3.0, std::min(belly + 1, last), spine.size());
    this->Set(Role::Belly, spine[belly], "spine joint nearest a third of the way to the neck");
    this->Set(Role::Chest, spine[chest], "spine joint nearest two thirds of the way to the neck");
  }

  SkeletonShape Shape;
};
}

RoleInference InferRoles(const Skeleton& skeleton, const double* pose)
{
  Inference inference(skeleton, pose);
  inference.Run();
  return std::move(inference.Result);
}

void AssignRoles(Skeleton& skeleton, const double* pose)
{
  int builtIn = 0;
  const RoleConvention* convention = MatchBuiltInConvention(skeleton, builtIn);
  if (convention && builtIn == RoleCount)
  {
    ApplyRoleConvention(*convention, skeleton);
    return;
  }
  RoleInference inferred = InferRoles(skeleton, pose);
  const int found = static_cast<int>(
    std::count_if(inferred.Roles.begin(), inferred.Roles.end(), [](int j) { return j >= 0; }));
  if (convention && builtIn * 2 >= RoleCount && builtIn >= found)
  {
    ApplyRoleConvention(*convention, skeleton);
    return;
  }
  skeleton.Roles = inferred.Roles;
  skeleton.RoleRules = std::move(inferred.Rules);
  skeleton.RoleConventionName =
    inferred.Method == "none" ? "none" : "inferred (" + inferred.Method + ")";
}

std::string SideContradiction(const Motion& motion)
{
  const Skeleton& skeleton = motion.Skel;
  for (const Role role : { Role::Root, Role::Neck, Role::LHip, Role::RHip, Role::LKnee, Role::RKnee,
         Role::LAnkle, Role::RAnkle })
  {
    if (skeleton.RoleJoint(role) < 0)
    {
      return std::string();
    }
  }
  // The joints of a side are distinct or no side can be told (stand-ins, one-legged rigs).
  if (skeleton.RoleJoint(Role::LHip) == skeleton.RoleJoint(Role::RHip) ||
    skeleton.RoleJoint(Role::LKnee) == skeleton.RoleJoint(Role::RKnee))
  {
    return std::string();
  }
  const int step = std::max(1, motion.FrameCount / 2000); // enough frames to vote, cheaply
  int clear = 0, mirrored = 0;
  for (int f = 0; f < motion.FrameCount; f += step)
  {
    const auto at = [&](Role role) { return Eigen::Vector3d(motion.Position(f, role)); };
    const Eigen::Vector3d up = at(Role::Neck) - at(Role::Root);
    Eigen::Vector3d forward = Eigen::Vector3d::Zero();
    double legs = 0;
    for (const auto& [hip, knee, ankle] :
      { std::array<Role, 3>{ Role::LHip, Role::LKnee, Role::LAnkle },
        std::array<Role, 3>{ Role::RHip, Role::RKnee, Role::RAnkle } })
    {
      const Eigen::Vector3d thigh = at(knee) - at(hip), leg = at(ankle) - at(hip);
      legs += leg.norm();
      const Eigen::Vector3d axis = leg.normalized();
      forward += thigh - thigh.dot(axis) * axis;
    }
    if (up.norm() < 1e-9 || legs < 1e-9)
    {
      continue;
    }
    const Eigen::Vector3d upward = up.normalized();
    forward -= forward.dot(upward) * upward;
    const Eigen::Vector3d apart = at(Role::LHip) - at(Role::RHip);
    if (forward.norm() < 0.05 * legs || apart.norm() < 1e-9)
    {
      continue; // straight legs: no forward to tell
    }
    const double side = apart.dot(upward.cross(forward.normalized()));
    if (std::abs(side) > 0.5 * apart.norm())
    {
      ++clear;
      mirrored += side < 0;
    }
  }
  if (clear < 20 || mirrored < 0.9 * clear)
  {
    return std::string();
  }
  return "the joint named as the left hip, '" +
    skeleton.Joints[skeleton.RoleJoint(Role::LHip)].Name + "', stands on the right and '" +
    skeleton.Joints[skeleton.RoleJoint(Role::RHip)].Name + "' on the left in " +
    std::to_string(mirrored) + " of " + std::to_string(clear) +
    " frames whose knees bend (forward): are the names mirrored? A role map sets the "
    "sides";
}

} // namespace mocap
