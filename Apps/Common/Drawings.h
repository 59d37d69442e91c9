// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Drawings.h
 * @brief What commands that mostly compute draw (eval --plot, bench growth --plot, template show
 * -o), declared apart from VTK: `mocap` itself links no VTK library, and hands the command lines
 * that draw to `mocap-draw`, which links these drawings (Drawings.cxx) and the drawing commands
 * (DrawingCommands.h). In `mocap` they throw: it never calls them (NoDrawings.cxx).
 */
#ifndef mocap_apps_Drawings_h
#define mocap_apps_Drawings_h

#include <iosfwd>
#include <string>
#include <vector>

namespace mocap
{
namespace apps
{

/// A column of a plotted table.
struct NamedColumn
{
  std::string Name;
  std::vector<double> Values;
};

/// Throws CommandError ("no X display: run under xvfb-run -a") unless an X display answers: what
/// a command that renders checks before doing any work (Debian's VTK renders through X).
void RequireDisplay();

/// Precision (columns after the first) against recall (the first), vtkMocapPrecisionRecallPlot,
/// to the image `path` (PNG or vector graphics by its extension).
void WritePrecisionRecallPlot(const std::vector<NamedColumn>& columns, const std::string& title,
  const std::string& path, std::ostream& err);

/// Each column after the first relative to its first row, against the first, log-log
/// (vtkMocapGrowthPlot), to the image `path`.
void WriteGrowthPlot(const std::vector<NamedColumn>& columns, const std::string& title,
  const std::string& sizeTitle, const std::string& path, std::ostream& err);

/// The motion template in the file `templatePath` as a heat map (vtkMocapTemplateHeatMap), a
/// `cellSize`-pixel square per cell, to the image `path`.
void WriteTemplateHeatMap(
  const std::string& templatePath, int cellSize, const std::string& path, std::ostream& err);

} // namespace apps
} // namespace mocap

#endif
