// SPDX-License-Identifier: BSD-3-Clause
#include "Commands/TemplateCommand.h"

#include "Common/Drawings.h"
#include "Common/Json.h"
#include "Common/ParameterOptions.h"
#include "Common/QueryArguments.h"
#include "Core/Diagnostics.h"
#include "Core/Motion.h"
#include "Index/IndexFile.h"
#include "Query/MotionTemplate.h"
#include "Query/QueryParameters.h"
#include "Readers/MotionLoader.h"

#include <algorithm>
#include <ostream>

namespace mocap
{
namespace apps
{

std::string TemplateCommand::Summary() const
{
  return "motion templates: learn one from examples of a class, show one as a heat map";
}

std::string TemplateCommand::Usage() const
{
  return "mocap template learn EXAMPLE[:START-END]... -o CLASS.mocaptpl [--label L]\n"
         "           [--index DB.mocapidx | --set A|B] [--mask-deviation D]\n"
         "       mocap template show CLASS.mocaptpl [-o HEATMAP.png] [--cell-size PX]\n"
         "\n"
         "learn aligns the examples' feature traces (how decisively every feature holds, at\n"
         "10 Hz) by DTW, averages them and masks the cells they disagree on (Müller and Röder,\n"
         "SCA 2006); it also chooses the features whose searches find candidates. The template\n"
         "matches indexes of the same feature groups: those of --index, or the set's defaults.\n"
         "show prints what the template holds and, with -o, draws it: a row per feature, a\n"
         "column per 0.1 s, white (0) to dark blue (1), masked cells pale red.\n"
         "\n"
         "Example: mocap template learn ../shared/data/hdm05/kickLFront1Reps/"
         "HDM_bd_kickLFront1Reps_00{1,2,3}_120.amc -o kick.mocaptpl\n"
         "         mocap query hdm05.mocapidx --template kick.mocaptpl";
}

void TemplateCommand::AddOptions(
  po::options_description& options, po::positional_options_description& positional)
{
  options.add_options()("action", po::value(&this->Action), "learn or show")("path",
    po::value(&this->Paths)->multitoken(),
    "learn: the examples, FILE[:START-END] (0-based, inclusive); show: the template")("output,o",
    po::value(&this->OutputPath),
    "learn: the template to write (.mocaptpl); show: a PNG heat map [Default: none]")("label",
    po::value(&this->Label), "learn: what the template is of, stored with it [Default: none]")(
    "index", po::value(&this->IndexPath),
    "learn: an index whose feature groups the template is for [Default: the --set's groups]")("set",
    po::value(&this->SetName)->default_value(this->SetName),
    "learn without --index: the feature set of the default groups, A or B");
  AddParameterOptions(options, TemplateParameters(), this->Learning);
  options.add_options()("cell-size", po::value(&this->CellSize)->default_value(this->CellSize),
    "show: pixels per cell side of the heat map, 1 to 64");
  this->Input.AddOptions(options);
  positional.add("action", 1).add("path", -1);
}

void TemplateCommand::Validate(const po::variables_map&)
{
  if (this->Action != "learn" && this->Action != "show")
  {
    throw UsageError("expected learn or show, found '" + this->Action + "'");
  }
  if (this->Action == "learn")
  {
    if (this->Paths.empty())
    {
      throw UsageError("learn: expected at least one example");
    }
    if (this->OutputPath.empty())
    {
      throw UsageError("learn: expected -o CLASS.mocaptpl");
    }
  }
  else if (this->Paths.size() != 1)
  {
    throw UsageError("show: expected one template, found " + std::to_string(this->Paths.size()));
  }
  if (this->SetName != "A" && this->SetName != "B")
  {
    throw UsageError("--set: expected A or B, found '" + this->SetName + "'");
  }
  this->Set = this->SetName[0];
  RequireRange("--cell-size", this->CellSize, 1, 64);
  this->Input.Validate();
}

std::vector<std::string> TemplateCommand::InputPaths() const
{
  std::vector<std::string> paths;
  for (const std::string& example : this->Paths)
  {
    paths.push_back(QueryArguments::Clip(example, "learn").Path);
  }
  if (!this->IndexPath.empty())
  {
    paths.push_back(this->IndexPath);
  }
  return this->Input.With(paths);
}

std::vector<NamedOutput> TemplateCommand::OutputPaths() const
{
  return { { "-o", this->OutputPath } };
}

int TemplateCommand::Execute(std::ostream& out, std::ostream& err)
{
  return this->Action == "learn" ? this->Learn(out, err) : this->Show(out, err);
}

int TemplateCommand::Learn(std::ostream& out, std::ostream& err)
{
  Diagnostics diagnostics;
  MotionDatabase database;
  if (!this->IndexPath.empty())
  {
    if (!LoadDatabase(this->IndexPath, database, diagnostics, IndexLocking::Take,
          this->Input.BaseLoadOptions().Limits))
    {
      ThrowIfErrors(diagnostics);
    }
  }
  else if (!database.Configure(MotionDatabase::DefaultGroups(this->Set), this->Set,
             QuirkVariant::BodyRelative, diagnostics))
  {
    ThrowIfErrors(diagnostics);
  }
  std::vector<Motion> motions(this->Paths.size());
  std::vector<TemplateExample> examples;
  for (std::size_t e = 0; e < this->Paths.size(); ++e)
  {
    const ExampleCut cut = QueryArguments::Clip(this->Paths[e], "learn");
    LoadOptions load;
    if (!this->Input.MakeLoadOptions(cut.Path, load, diagnostics) ||
      !LoadMotion(load, motions[e], diagnostics))
    {
      ThrowIfErrors(diagnostics);
    }
    int first = 0, last = -1;
    cut.Frames(motions[e].FrameRate, first, last);
    examples.push_back({ &motions[e], first, last });
  }
  PrintWarnings(diagnostics, err);
  MotionTemplate learnt;
  if (!LearnTemplate(database, examples, this->Learning, learnt, diagnostics))
  {
    ThrowIfErrors(diagnostics);
  }
  learnt.Label = this->Label;
  if (!SaveTemplate(learnt, this->OutputPath, diagnostics))
  {
    ThrowIfErrors(diagnostics);
  }
  out << "template " << this->OutputPath << ": " << learnt.Examples
      << (learnt.Examples == 1 ? " example, " : " examples, ") << learnt.Columns << " columns ("
      << FormatNumber("%.1f s", learnt.Seconds()) << ") x " << learnt.FeatureCount()
      << " features, " << FormatNumber("%.0f%%", 100 * learnt.MaskedFraction())
      << " of cells masked; searches on "
      << (learnt.SearchFeatures.empty() ? std::string("every feature") : learnt.SearchFeatures)
      << "\n";
  return 0;
}

int TemplateCommand::Show(std::ostream& out, std::ostream& err)
{
  MotionTemplate shown;
  Diagnostics diagnostics;
  LoadTemplate(this->Paths.front(), shown, diagnostics);
  ThrowIfErrors(diagnostics);
  out << "template " << this->Paths.front() << "\n"
      << "label: " << (shown.Label.empty() ? std::string("(none)") : shown.Label) << "\n"
      << "examples: " << shown.Examples << "\n"
      << "duration: " << FormatNumber("%.1f s", shown.Seconds()) << " (" << shown.Columns
      << " columns at 10 Hz)\n"
      << "features: " << shown.FeatureCount()
      << ", masked cells: " << FormatNumber("%.0f%%", 100 * shown.MaskedFraction()) << "\n"
      << "searches on: "
      << (shown.SearchFeatures.empty() ? std::string("every feature") : shown.SearchFeatures)
      << "\n";
  // The features the examples move most, which count most in matching.
  std::vector<std::size_t> order(shown.Features.size());
  for (std::size_t f = 0; f < order.size(); ++f)
  {
    order[f] = f;
  }
  std::sort(order.begin(), order.end(),
    [&](std::size_t a, std::size_t b) { return shown.Activity[a] > shown.Activity[b]; });
  out << "most active:";
  for (std::size_t k = 0; k < std::min<std::size_t>(5, order.size()); ++k)
  {
    out << (k ? ", " : " ") << shown.Features[order[k]];
  }
  out << "\n";
  if (!this->OutputPath.empty())
  {
    WriteTemplateHeatMap(this->Paths.front(), this->CellSize, this->OutputPath, err);
    out << "heat map: " << this->OutputPath << " (" << shown.Columns * this->CellSize << " x "
        << shown.FeatureCount() * this->CellSize << " px, a row per feature, first on top)\n";
  }
  return 0;
}

} // namespace apps
} // namespace mocap
