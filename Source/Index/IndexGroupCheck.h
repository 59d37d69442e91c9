// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file IndexGroupCheck.h
 * @brief The checks of one feature group's arrays in an index file that the file must pass
 * before a query reads them (Reliability.md, "Index integrity"): every number within range and
 * consistent with the documents, as the builder would have written.
 */
#ifndef mocap_IndexGroupCheck_h
#define mocap_IndexGroupCheck_h

#include "Core/ArrayView.h"
#include "Core/Diagnostics.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace mocap
{
class IndexStorage;
class InvertedIndex;

// How much of the lists a group check proves. Exact: each list holds exactly the segments of
// its code, as a build writes them. Bounds: each list holds increasing segments of the index, all
// a query's reads rely on (a file that passes its checksums yet lies about which segments have a
// code could as well lie about the codes: no check catches that); the lists of one code each
// are read one after another, where Exact reads them at the pace of the segments, at random.
enum class ListCheck
{
  Exact,
  Bounds,
};

/// The check of a group's `index` (viewing `storage`), its documents' `starts` and its lists'
/// `listOffsets`, against the documents' `frameCounts`, as an IndexStorage section checks it.
std::function<bool(Diagnostics&)> GroupArraysCheck(const IndexStorage& storage, std::string path,
  const InvertedIndex& index, ArrayView<std::uint32_t> starts, ArrayView<std::uint32_t> listOffsets,
  std::shared_ptr<const std::vector<int>> frameCounts, ListCheck lists);

} // namespace mocap

#endif
