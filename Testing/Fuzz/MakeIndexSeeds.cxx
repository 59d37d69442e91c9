// SPDX-License-Identifier: BSD-3-Clause
// Writes FuzzIndex's seeds into a folder: real index files, each prefixed with CheckIndex's mode
// byte 0. Generated at fuzzing time rather than stored, so they carry this build's feature
// definitions.
#include "FuzzChecks.h"

#include "Index/IndexFile.h"

#include <cstdio>
#include <fstream>
#include <string>

namespace
{
bool WriteSeed(const mocap::MotionDatabase& database, const std::string& path)
{
  std::ofstream out(path, std::ios::binary);
  out << '\0' << mocap::SerializeDatabase(database);
  return static_cast<bool>(out);
}
}

int main(int argc, char** argv)
{
  if (argc != 2)
  {
    std::fprintf(stderr, "usage: MakeIndexSeeds FOLDER\n");
    return 2;
  }
  const std::string folder = argv[1];
  mocap::MotionDatabase empty;
  mocap::Diagnostics diagnostics;
  empty.Configure({ "A.kneeRightAngle" }, 'A', mocap::QuirkVariant::BodyRelative, diagnostics);
  const bool written = WriteSeed(empty, folder + "/empty.seed") &&
    WriteSeed(mocap::fuzz::SeedDatabase(), folder + "/two-documents.seed");
  return written ? 0 : 1;
}
