// SPDX-License-Identifier: BSD-3-Clause
#include "Query/PoseDtw.h"

#include "Core/Motion.h"
#include "Features/BodyMeasures.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mocap
{
namespace
{
float PoseCost(const float* a, const float* b)
{
  float sum = 0;
  for (int k = 0; k < PoseSequence::Dimensions; k += 3)
  {
    const float dx = a[k] - b[k], dy = a[k + 1] - b[k + 1], dz = a[k + 2] - b[k + 2];
    sum += std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  return sum / (PoseSequence::Dimensions / 3);
}

struct Candidate
{
  float Cost;
  int Start; ///< sample
  int End;   ///< sample
};

// Subsequence DTW of the query against one document: per end sample, the best normalised cost
// and the start sample of its path.
void Accumulate(const PoseSequence& document, const PoseSequence& query, std::vector<float>& delta,
  std::vector<int>& starts)
{
  const int m = document.Samples, n = query.Samples;
  constexpr float infinity = std::numeric_limits<float>::infinity();
  // Rows i-2, i-1, i of the accumulated cost and of the path starts.
  std::vector<float> cost[3] = { std::vector<float>(m, infinity), std::vector<float>(m, infinity),
    std::vector<float>(m, infinity) };
  std::vector<int> from[3] = { std::vector<int>(m, 0), std::vector<int>(m, 0),
    std::vector<int>(m, 0) };
  for (int i = 0; i < n; ++i)
  {
    std::vector<float>& row = cost[i % 3];
    std::vector<int>& rowFrom = from[i % 3];
    const std::vector<float>& up = cost[(i + 2) % 3];  // i - 1
    const std::vector<float>& up2 = cost[(i + 1) % 3]; // i - 2
    const std::vector<int>& upFrom = from[(i + 2) % 3];
    const std::vector<int>& up2From = from[(i + 1) % 3];
    const float* q = query.Pose(i);
    for (int j = 0; j < m; ++j)
    {
      const float c = PoseCost(q, document.Pose(j));
      if (i == 0)
      {
        row[j] = c; // the path may start at any sample
        rowFrom[j] = j;
        continue;
      }
      float best = infinity;
      int start = 0;
      if (j >= 1 && up[j - 1] + c < best)
      {
        best = up[j - 1] + c;
        start = upFrom[j - 1];
      }
      if (j >= 2 && up[j - 2] + c < best)
      {
        best = up[j - 2] + c;
        start = upFrom[j - 2];
      }
      if (i >= 2 && j >= 1 && up2[j - 1] + 2 * c < best)
      {
        best = up2[j - 1] + 2 * c;
        start = up2From[j - 1];
      }
      row[j] = best;
      rowFrom[j] = start;
    }
  }
  const std::vector<float>& last = cost[(n - 1) % 3];
  const std::vector<int>& lastFrom = from[(n - 1) % 3];
  delta.resize(m);
  starts.assign(lastFrom.begin(), lastFrom.end());
  for (int j = 0; j < m; ++j)
  {
    delta[j] = last[j] / n;
  }
}

// Repeatedly the global minimum while within the threshold, suppressing the neighbourhood of each
// hit's end and refusing paths that start where a recorded hit starts (Retrieval.md, "Methods
// compared").
std::vector<Candidate> ExtractHits(
  std::vector<float>& delta, const std::vector<int>& starts, double threshold, int limit)
{
  std::vector<Candidate> hits;
  std::vector<bool> blockedStart(delta.size(), false);
  const int m = static_cast<int>(delta.size());
  constexpr float infinity = std::numeric_limits<float>::infinity();
  while (static_cast<int>(hits.size()) < limit)
  {
    const auto best = std::min_element(delta.begin(), delta.end());
    if (best == delta.end() || !(*best <= threshold))
    {
      break;
    }
    const int end = static_cast<int>(best - delta.begin());
    const int start = starts[end];
    const int length = end - start + 1;
    const int from = std::max(0, end - length / 2), to = std::min(m - 1, end + length / 10);
    const bool recorded = !blockedStart[start];
    if (recorded)
    {
      hits.push_back({ *best, start, end });
      const int blockFrom = std::max(0, start - length / 10);
      const int blockTo = std::min(m - 1, start + length / 2);
      std::fill(blockedStart.begin() + blockFrom, blockedStart.begin() + blockTo + 1, true);
    }
    std::fill(delta.begin() + from, delta.begin() + to + 1, infinity);
    delta[end] = infinity;
  }
  return hits;
}
}

bool MakePoseSequence(const Motion& motion, int first, int last, int step, PoseSequence& poses,
  Diagnostics& diagnostics)
{
  const std::vector<Role> roles = AllRoles();
  if (!RequireRoles(motion.Skel, roles, motion.SourcePath, diagnostics))
  {
    return false;
  }
  last = last < 0 ? motion.FrameCount - 1 : last;
  step = std::max(1, step);
  poses = PoseSequence();
  poses.First = first;
  poses.Last = last;
  poses.Step = step;
  poses.Samples = last >= first ? (last - first) / step + 1 : 0;
  poses.Values.resize(std::size_t(poses.Samples) * PoseSequence::Dimensions);
  const double bodyLength = BodyMeasures::FromFirstFrame(motion)[Measure::BodyLength];
  const double scale = bodyLength > 0 ? 1.0 / bodyLength : 1.0;
  for (int s = 0; s < poses.Samples; ++s)
  {
    const int frame = poses.Frame(s);
    const Eigen::Vector3d root = motion.Position(frame, Role::Root);
    // Heading: the hip axis (right to left) projected on the floor becomes +X, so +Z is forward.
    const Eigen::Vector3d hips =
      motion.Position(frame, Role::LHip) - motion.Position(frame, Role::RHip);
    const double heading = std::atan2(-hips.z(), hips.x());
    const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(-heading, Eigen::Vector3d::UnitY()).toRotationMatrix();
    float* out = poses.Values.data() + std::size_t(s) * PoseSequence::Dimensions;
    for (Role role : roles)
    {
      if (role == Role::Root)
      {
        continue;
      }
      const Eigen::Vector3d p = scale * (turn * (motion.Position(frame, role) - root));
      *out++ = static_cast<float>(p.x());
      *out++ = static_cast<float>(p.y());
      *out++ = static_cast<float>(p.z());
    }
  }
  return true;
}

std::vector<FrameHit> SearchPoseDtw(const std::vector<PoseSequence>& documents,
  const PoseSequence& query, const PoseDtwOptions& options)
{
  std::vector<FrameHit> hits;
  if (query.Samples == 0)
  {
    return hits;
  }
  std::vector<float> delta;
  std::vector<int> starts;
  for (std::size_t d = 0; d < documents.size(); ++d)
  {
    const PoseSequence& document = documents[d];
    if (document.Samples == 0)
    {
      continue;
    }
    Accumulate(document, query, delta, starts);
    for (const Candidate& c :
      ExtractHits(delta, starts, options.Threshold, options.HitsPerDocument))
    {
      FrameHit hit;
      hit.Document = static_cast<std::uint32_t>(d);
      hit.StartFrame = document.Frame(c.Start);
      hit.EndFrame = std::min(document.Frame(c.End) + document.Step - 1, document.Last);
      hit.Score = c.Cost;
      hits.push_back(hit);
    }
  }
  std::stable_sort(hits.begin(), hits.end(),
    [](const FrameHit& a, const FrameHit& b) { return a.Score < b.Score; });
  if (options.Top > 0 && static_cast<int>(hits.size()) > options.Top)
  {
    hits.resize(options.Top);
  }
  return hits;
}

} // namespace mocap
