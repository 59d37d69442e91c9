// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file RelationalFeatures.h
 * @brief Evaluates a feature selection frame by frame over a motion: the boolean feature matrix
 * and the feature-vector code of every frame.
 */
#ifndef mocap_RelationalFeatures_h
#define mocap_RelationalFeatures_h

#include "Core/Diagnostics.h"
#include "Features/FeatureSelection.h"
#include "Features/FeatureTrace.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mocap
{
struct Motion;

struct FeatureMatrix
{
  std::vector<std::string> Ids;
  int FrameCount = 0;
  /// FrameCount x FeatureCount values 0/1, frame-major.
  std::vector<std::uint8_t> Bits;
  /// Per frame, sum of 2^i * b_i over the selection's order (its first 64 features).
  std::vector<std::uint64_t> Codes;

  int FeatureCount() const { return static_cast<int>(this->Ids.size()); }
  std::uint8_t Bit(int frame, int feature) const
  {
    return this->Bits[static_cast<std::size_t>(frame) * this->Ids.size() + feature];
  }
  /// One feature's values over all frames.
  std::vector<std::uint8_t> Column(int feature) const;
  /// Index of a feature identifier, or -1.
  int Find(const std::string& id) const;
};

/// Computes the selected features of every frame. Body measures come from frame 0. Fails (one
/// error listing missing roles and available joints) when the skeleton lacks a role in use.
/// With `trace`, also how decisively each feature holds, at TraceRate (FeatureTrace.h).
bool ComputeFeatures(const Motion& motion, const FeatureSelection& selection, FeatureMatrix& matrix,
  Diagnostics& diagnostics, FeatureTrace* trace = nullptr);

/// The real-valued scalar a feature thresholds, per frame (for plots, tests and debugging);
/// empty when the skeleton lacks a role the feature reads.
std::vector<double> FeatureScalar(const Motion& motion, const FeatureDefinition& feature,
  QuirkVariant variant = QuirkVariant::BodyRelative);

} // namespace mocap

#endif
