// SPDX-License-Identifier: BSD-3-Clause
#include "Query/AutomaticFeatures.h"

#include "Core/Motion.h"
#include "Features/RelationalFeatures.h"

#include <algorithm>
#include <cmath>

namespace mocap
{
namespace
{
struct FeatureRuns
{
  std::string Id;
  int Switches = 0;
  int Flicker = 0;     ///< interior runs shorter than the minimum
  int ShortestRun = 0; ///< over interior runs; the clip length when there are none
  bool OnThroughout = false;
  double Activity = 0; ///< FeatureActivity, the least over the examples
};

FeatureRuns Analyse(const FeatureMatrix& matrix, int feature, int first, int last, int minimumRun)
{
  FeatureRuns runs;
  runs.Id = matrix.Ids[feature];
  runs.ShortestRun = last - first + 1;
  int runStart = first;
  for (int frame = first + 1; frame <= last + 1; ++frame)
  {
    if (frame <= last && matrix.Bit(frame, feature) == matrix.Bit(frame - 1, feature))
    {
      continue;
    }
    // A run [runStart, frame - 1] ends; border runs may be cut by the clip and are no flicker.
    const int length = frame - runStart;
    const bool interior = runStart > first && frame <= last;
    if (interior)
    {
      runs.ShortestRun = std::min(runs.ShortestRun, length);
      runs.Flicker += length < minimumRun;
    }
    runs.Switches += frame <= last;
    runStart = frame;
  }
  runs.OnThroughout = runs.Switches == 0 && matrix.Bit(first, feature) == 1;
  return runs;
}
}

FeatureChoice ChooseFeatures(
  const std::vector<ExampleFeatures>& examples, const FeatureChoiceOptions& options)
{
  FeatureChoice choice;
  if (examples.empty())
  {
    return choice;
  }
  // Per feature (in the first example's order), its runs merged over the examples.
  std::vector<FeatureRuns> merged;
  std::vector<bool> qualifies;
  for (const ExampleFeatures& example : examples)
  {
    const int minimumRun =
      std::max(2, static_cast<int>(std::lround(options.MinimumRunSeconds * example.FrameRate)));
    std::size_t k = 0;
    for (const FeatureMatrix& matrix : example.Matrices)
    {
      for (int f = 0; f < matrix.FeatureCount(); ++f, ++k)
      {
        FeatureRuns runs = Analyse(matrix, f, example.First, example.Last, minimumRun);
        runs.Activity = k < example.Activity.size() ? example.Activity[k] : 0.0;
        const bool ok = runs.Flicker == 0 && (runs.Switches > 0 || runs.OnThroughout);
        if (k == merged.size())
        {
          merged.push_back(runs);
          qualifies.push_back(ok);
          continue;
        }
        qualifies[k] = qualifies[k] && ok;
        merged[k].Switches = std::max(merged[k].Switches, runs.Switches);
        merged[k].ShortestRun = std::min(merged[k].ShortestRun, runs.ShortestRun);
        merged[k].Activity = std::min(merged[k].Activity, runs.Activity);
      }
    }
  }
  std::vector<FeatureRuns> switching, steady;
  for (std::size_t k = 0; k < merged.size(); ++k)
  {
    if (!qualifies[k])
    {
      choice.Masked.push_back(merged[k].Id);
    }
    else
    {
      (merged[k].Switches > 0 ? switching : steady).push_back(merged[k]);
    }
  }
  // The features whose body parts move most in the example first (a left kick's left foot, not
  // its swinging hands), the steadiest first among equals; or the steadiest first.
  std::stable_sort(switching.begin(), switching.end(),
    [&options](const FeatureRuns& a, const FeatureRuns& b)
    {
      if (options.Order == FeatureOrder::Activity && a.Activity != b.Activity)
      {
        return a.Activity > b.Activity;
      }
      return a.ShortestRun > b.ShortestRun;
    });
  switching.insert(switching.end(), steady.begin(), steady.end());
  for (std::size_t k = 0; k < switching.size(); ++k)
  {
    const FeatureRuns& runs = switching[k];
    if (static_cast<int>(k) >= options.MaximumFeatures)
    {
      choice.Masked.push_back(runs.Id);
      continue;
    }
    (runs.Switches > 0 ? choice.Switching : choice.SteadyOn).push_back(runs.Id);
    choice.Features += (choice.Features.empty() ? "" : ",") + runs.Id;
    ChosenFeature reason;
    reason.Id = runs.Id;
    reason.Switches = runs.Switches;
    reason.ShortestRunSeconds = runs.ShortestRun / examples.front().FrameRate;
    reason.Activity = runs.Activity;
    reason.Qualifying = switching.size();
    reason.RankOfActivity = 1 +
      static_cast<std::size_t>(std::count_if(switching.begin(), switching.end(),
        [&runs](const FeatureRuns& other) { return other.Activity > runs.Activity; }));
    choice.Reasons.push_back(reason);
  }
  return choice;
}

namespace
{
// The mean root-relative speed of each role over frames [first, last] of a motion, computed
// when first asked for: the features of a query's groups and of its traces read the same roles.
class RoleSpeeds
{
public:
  RoleSpeeds(const Motion& motion, int first, int last)
    : M(motion)
    , First(first)
    , Last(last)
    , Root(motion.Skel.RoleJoint(Role::Root))
    , Speeds(RoleCount, -1.0)
  {
  }

  double operator()(Role role)
  {
    double& cached = this->Speeds[static_cast<int>(role)];
    const int joint = this->M.Skel.RoleJoint(role);
    if (cached < 0 && joint >= 0 && this->Root >= 0 && this->Last > this->First)
    {
      double sum = 0;
      for (int frame = this->First; frame < this->Last; ++frame)
      {
        const Eigen::Vector3d now =
          this->M.Position(frame, joint) - this->M.Position(frame, this->Root);
        const Eigen::Vector3d next =
          this->M.Position(frame + 1, joint) - this->M.Position(frame + 1, this->Root);
        sum += (next - now).norm();
      }
      cached = sum * this->M.FrameRate / (this->Last - this->First);
    }
    return std::max(cached, 0.0);
  }

private:
  const Motion& M;
  int First, Last, Root;
  std::vector<double> Speeds;
};

std::vector<const FeatureDefinition*> GroupFeatures(const MotionDatabase& database)
{
  std::vector<const FeatureDefinition*> features;
  for (const FeatureGroupIndex& group : database.Groups)
  {
    features.insert(
      features.end(), group.Selection.Features.begin(), group.Selection.Features.end());
  }
  return features;
}

std::vector<double> ActivityOf(
  const std::vector<const FeatureDefinition*>& features, RoleSpeeds& speeds)
{
  std::vector<double> activity;
  for (const FeatureDefinition* feature : features)
  {
    double fastest = 0;
    for (Role role : feature->RolesUsed())
    {
      fastest = std::max(fastest, speeds(role));
    }
    activity.push_back(fastest);
  }
  return activity;
}
}

std::vector<double> FeatureActivity(
  const MotionDatabase& database, const Motion& motion, int first, int last)
{
  return FeatureActivity(GroupFeatures(database), motion, first, last);
}

std::vector<double> FeatureActivity(
  const std::vector<const FeatureDefinition*>& features, const Motion& motion, int first, int last)
{
  RoleSpeeds speeds(motion, first, last);
  return ActivityOf(features, speeds);
}

FeatureChoice ChooseSearches(
  const std::vector<ExampleFeatures>& examples, const FeatureChoiceOptions& options, int searches)
{
  FeatureChoiceOptions all = options;
  all.MaximumFeatures = std::max(1, options.MaximumFeatures) * std::max(1, searches);
  FeatureChoice choice = ChooseFeatures(examples, all);
  // The kept features in order, a search per MaximumFeatures of them.
  std::string features;
  for (std::size_t k = 0; k < choice.Reasons.size(); ++k)
  {
    const bool next = k > 0 && k % std::max(1, options.MaximumFeatures) == 0;
    features += (k == 0 ? "" : next ? ";" : ",") + choice.Reasons[k].Id;
  }
  choice.Features = features;
  return choice;
}

bool ResolveExampleFrames(const Motion& clip, int first, int& last, Diagnostics& diagnostics)
{
  if (last < 0)
  {
    last = clip.FrameCount - 1;
  }
  if (first < 0 || first > last || last >= clip.FrameCount)
  {
    diagnostics.Error(clip.SourcePath.empty() ? "query" : clip.SourcePath, 0,
      "expected example frames within 0.." + std::to_string(clip.FrameCount - 1) +
        " with start <= end, found " + std::to_string(first) + "-" + std::to_string(last));
    return false;
  }
  return true;
}

bool DescribeExample(const MotionDatabase& database, const Motion& clip, int first, int last,
  ExampleFeatures& features, Diagnostics& diagnostics)
{
  features.First = first;
  features.Last = last;
  features.FrameRate = clip.FrameRate;
  if (!ResolveExampleFrames(clip, features.First, features.Last, diagnostics) ||
    !database.ComputeGroupFeatures(clip, features.Matrices, diagnostics, &features.Trace))
  {
    return false;
  }
  RoleSpeeds speeds(clip, features.First, features.Last);
  features.Activity = ActivityOf(GroupFeatures(database), speeds);
  features.TraceActivity = ActivityOf(database.TraceFeatures.Features, speeds);
  return true;
}

FeatureChoice ChooseFeatures(const std::vector<FeatureMatrix>& matrices, int first, int last,
  double frameRate, const FeatureChoiceOptions& options)
{
  return ChooseFeatures({ ExampleFeatures{ matrices, first, last, frameRate } }, options);
}

bool ChooseQueryFeatures(const MotionDatabase& database, const Motion& example, int first, int last,
  const FeatureChoiceOptions& options, FeatureChoice& choice, Diagnostics& diagnostics)
{
  std::vector<FeatureMatrix> matrices;
  if (!database.ComputeGroupFeatures(example, matrices, diagnostics))
  {
    return false;
  }
  const int end = last < 0 ? example.FrameCount - 1 : last;
  choice = ChooseFeatures({ ExampleFeatures{ matrices, first, end, example.FrameRate,
                            FeatureActivity(database, example, first, end) } },
    options);
  return true;
}

} // namespace mocap
