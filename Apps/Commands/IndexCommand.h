// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file IndexCommand.h
 * @brief `mocap index`: builds or extends a persistent inverted-list index of motion files.
 */
#ifndef mocap_apps_IndexCommand_h
#define mocap_apps_IndexCommand_h

#include "Common/Command.h"
#include "Common/MotionInput.h"
#include "Index/MotionDatabase.h"

#include <sys/types.h>

#include <vector>

namespace mocap
{
namespace apps
{

class IndexCommand : public Command
{
public:
  std::string Name() const override { return "index"; }
  mocapCommandOverrides();
  void Validate(const po::variables_map& variables) override;
  std::vector<std::string> InputPaths() const override { return this->Input.With(this->Paths); }
  std::vector<NamedOutput> OutputPaths() const override { return { { "-o", this->OutputPath } }; }

private:
  // What identifies one version of the index file: a rename gives a new inode.
  struct IndexStamp
  {
    bool Exists = false;
    dev_t Device = 0;
    ino_t Inode = 0;
    off_t Size = 0;
    time_t Seconds = 0;
    long Nanoseconds = 0;
    bool operator==(const IndexStamp& o) const
    {
      return Exists == o.Exists && Device == o.Device && Inode == o.Inode && Size == o.Size &&
        Seconds == o.Seconds && Nanoseconds == o.Nanoseconds;
    }
  };
  static IndexStamp StampOf(const std::string& path);
  /// Saves under the exclusive lock, first merging in what another run appended meanwhile.
  void Commit(MotionDatabase& database, std::size_t firstNew, const IndexStamp& loadedStamp,
    std::ostream& err) const;

  std::vector<std::string> Paths;
  std::string OutputPath;
  std::string Set;
  std::string Groups;
  std::string Quirks;
  bool Append = false;
  bool Quiet = false;
  int Threads = 0;
  MotionInput Input;
};

} // namespace apps
} // namespace mocap

#endif
