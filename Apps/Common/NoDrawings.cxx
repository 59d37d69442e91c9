// SPDX-License-Identifier: BSD-3-Clause
// The drawings of Drawings.h in `mocap`, which links no VTK: it hands every command line that
// draws to `mocap-draw` before running it (mocap.cxx), so these are never reached.
#include "Common/Command.h"
#include "Common/Drawings.h"

namespace mocap
{
namespace apps
{
namespace
{
[[noreturn]] void DrawsElsewhere()
{
  throw CommandError("internal error: a drawing reached mocap, which hands them to mocap-draw");
}
}

void RequireDisplay()
{
  DrawsElsewhere();
}

void WritePrecisionRecallPlot(
  const std::vector<NamedColumn>&, const std::string&, const std::string&, std::ostream&)
{
  DrawsElsewhere();
}

void WriteGrowthPlot(const std::vector<NamedColumn>&, const std::string&, const std::string&,
  const std::string&, std::ostream&)
{
  DrawsElsewhere();
}

void WriteTemplateHeatMap(const std::string&, int, const std::string&, std::ostream&)
{
  DrawsElsewhere();
}

} // namespace apps
} // namespace mocap
