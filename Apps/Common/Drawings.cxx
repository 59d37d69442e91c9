// SPDX-License-Identifier: BSD-3-Clause
#include "Common/Drawings.h"

#include "Common/ImageOutput.h"
#include "Common/VtkPipeline.h"

#include "vtkDoubleArray.h"
#include "vtkMocapGrowthPlot.h"
#include "vtkMocapPrecisionRecallPlot.h"
#include "vtkMocapTemplateFilter.h"
#include "vtkMocapTemplateHeatMap.h"
#include "vtkNew.h"
#include "vtkTable.h"

namespace mocap
{
namespace apps
{
namespace
{
void FillTable(const std::vector<NamedColumn>& columns, vtkTable* table)
{
  for (const NamedColumn& column : columns)
  {
    vtkNew<vtkDoubleArray> values;
    values->SetName(column.Name.c_str());
    values->SetNumberOfValues(static_cast<vtkIdType>(column.Values.size()));
    for (std::size_t k = 0; k < column.Values.size(); ++k)
    {
      values->SetValue(static_cast<vtkIdType>(k), column.Values[k]);
    }
    table->AddColumn(values);
  }
}
}

void WritePrecisionRecallPlot(const std::vector<NamedColumn>& columns, const std::string& title,
  const std::string& path, std::ostream& err)
{
  vtkNew<vtkTable> table;
  FillTable(columns, table);
  vtkNew<vtkMocapPrecisionRecallPlot> plot;
  plot->SetInputData(table);
  plot->SetTitle(title.c_str());
  ImageOutput image(plot, path);
  UpdatePipeline(plot, { plot }, err);
  image.Write();
}

void WriteGrowthPlot(const std::vector<NamedColumn>& columns, const std::string& title,
  const std::string& sizeTitle, const std::string& path, std::ostream& err)
{
  vtkNew<vtkTable> table;
  FillTable(columns, table);
  vtkNew<vtkMocapGrowthPlot> plot;
  plot->SetInputData(table);
  plot->SetTitle(title.c_str());
  plot->SetSizeTitle(sizeTitle.c_str());
  ImageOutput image(plot, path);
  UpdatePipeline(plot, { plot }, err);
  image.Write();
}

void WriteTemplateHeatMap(
  const std::string& templatePath, int cellSize, const std::string& path, std::ostream& err)
{
  vtkNew<vtkMocapTemplateFilter> filter;
  filter->SetFileName(templatePath.c_str());
  vtkNew<vtkMocapTemplateHeatMap> heatMap;
  heatMap->SetInputConnection(filter->GetOutputPort());
  heatMap->SetCellSize(cellSize);
  ImageOutput image(heatMap, path);
  UpdatePipeline(heatMap, { filter, heatMap }, err);
  image.Write();
}

} // namespace apps
} // namespace mocap
