// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Programs.h
 * @brief The two programs of the command line and where each finds the other: `mocap`, which
 * computes and links no VTK library, and `mocap-draw`, which runs what draws (Drawings.h). In the
 * build tree they lie side by side; installed, `mocap` in bin/ and `mocap-draw` in
 * libexec/mocap/.
 */
#ifndef mocap_apps_Programs_h
#define mocap_apps_Programs_h

#include <string>
#include <vector>

namespace mocap
{
namespace apps
{

/// Where `mocap-draw` may lie, first to last, seen from this program.
std::vector<std::string> DrawingProgramPlaces();

/// The `mocap` that computes: this program, unless it is mocap-draw (whose `mocap` lies beside it,
/// or in ../../bin installed); what benchmarks run, so that they time what users run.
std::string ComputingProgram();

} // namespace apps
} // namespace mocap

#endif
