// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file EvalCommand.h
 * @brief `mocap eval`: precision, recall, F1 and average precision per class of query by example
 * over labelled recordings (Documentation/Retrieval.md, "Protocol").
 */
#ifndef mocap_apps_EvalCommand_h
#define mocap_apps_EvalCommand_h

#include "Common/Command.h"
#include "Common/MotionInput.h"
#include "Common/QueryArguments.h"
#include "Query/PoseDtw.h"

#include <vector>

namespace mocap
{
namespace apps
{

class EvalCommand : public Command
{
public:
  EvalCommand();
  std::string Name() const override { return "eval"; }
  /// --plot draws the precision/recall curves.
  bool Draws(const std::vector<std::string>& arguments) const override
  {
    return GivesOption(arguments, "plot");
  }
  mocapCommandOverrides();
  void Validate(const po::variables_map& variables) override;
  std::vector<std::string> InputPaths() const override
  {
    return this->Input.With(this->EvalInputs());
  }
  std::vector<NamedOutput> OutputPaths() const override
  {
    return { { "-o", this->OutputPath }, { "--plot", this->PlotPath },
      { "--judgements", this->JudgementsPath } };
  }

private:
  /// The database paths, the labels table and the --queries paths.
  std::vector<std::string> EvalInputs() const;

  std::vector<std::string> Paths;
  std::string LabelsPath;
  std::string LabelPattern;
  std::vector<std::string> QueryPaths;
  std::vector<std::string> DistractorPaths;
  bool CrossSubject = false;
  int Examples = 1;
  std::string Method;
  double DtwThreshold = 0;
  int DtwStep = 1;
  std::string Format;
  std::string OutputPath;
  std::string PlotPath;
  std::string JudgementsPath;
  bool Quiet = false;
  int Threads = 0; ///< -j: queries at once (0: every hardware thread)
  QueryArguments Query;
  MotionInput Input;
};

} // namespace apps
} // namespace mocap

#endif
