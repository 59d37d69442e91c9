// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AsfReader.h
 * @brief Acclaim skeleton (ASF) parser: `:units`, `:root`, `:bonedata`, `:hierarchy`.
 *
 * Produces one joint for the root and one per bone, placed at the bone's far end
 * (DataModel.md, "Canonical roles"). Lengths stay in file units: `:units length` is recorded, not
 * applied.
 */
#ifndef mocap_AsfReader_h
#define mocap_AsfReader_h

#include "Core/Diagnostics.h"
#include "Core/InputLimits.h"
#include "Core/Skeleton.h"

#include <string>
#include <string_view>

namespace mocap
{

/// Parses ASF text; `path` names the source in messages. Returns false after one error.
bool ParseAsfString(std::string_view text, std::string_view path, Skeleton& skeleton,
  Diagnostics& diagnostics, const InputLimits& limits = InputLimits());
bool ReadAsfFile(const std::string& path, Skeleton& skeleton, Diagnostics& diagnostics,
  const InputLimits& limits = InputLimits());

} // namespace mocap

#endif
