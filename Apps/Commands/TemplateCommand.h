// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TemplateCommand.h
 * @brief `mocap template learn|show`: motion templates (Müller and Röder, SCA 2006) learnt from
 * examples of one motion class, for `mocap query --template`; shown as a summary and a heat map.
 */
#ifndef mocap_apps_TemplateCommand_h
#define mocap_apps_TemplateCommand_h

#include "Common/Command.h"
#include "Common/MotionInput.h"
#include "Query/MotionTemplate.h"

#include <string>
#include <vector>

namespace mocap
{
namespace apps
{

class TemplateCommand : public Command
{
public:
  std::string Name() const override { return "template"; }
  /// show -o draws the heat map.
  bool Draws(const std::vector<std::string>& arguments) const override
  {
    return !arguments.empty() && arguments.front() == "show" &&
      GivesOption(arguments, "output", 'o');
  }
  mocapCommandOverrides();
  void Validate(const po::variables_map& variables) override;
  std::vector<std::string> InputPaths() const override;
  std::vector<NamedOutput> OutputPaths() const override;

private:
  int Learn(std::ostream& out, std::ostream& err);
  int Show(std::ostream& out, std::ostream& err);

  std::string Action;
  std::vector<std::string> Paths; ///< learn: examples FILE[:START-END]; show: the template
  std::string OutputPath;
  std::string IndexPath;
  std::string Label;
  char Set = 'A';
  std::string SetName = "A";
  TemplateOptions Learning; ///< every parameter of TemplateParameters(), as given
  int CellSize = 8;
  MotionInput Input;
};

} // namespace apps
} // namespace mocap

#endif
