// SPDX-License-Identifier: BSD-3-Clause
#include "Core/JointNames.h"

#include <algorithm>
#include <array>
#include <cctype>

namespace mocap
{
namespace
{
bool IsLower(char c)
{
  return std::islower(static_cast<unsigned char>(c)) != 0;
}
bool IsUpper(char c)
{
  return std::isupper(static_cast<unsigned char>(c)) != 0;
}
bool IsDigit(char c)
{
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}
bool IsAlphanumeric(char c)
{
  return std::isalnum(static_cast<unsigned char>(c)) != 0;
}

// Words rigs add to every joint name: namespaces, exporter and add-on prefixes, helper markers.
constexpr std::array<std::string_view, 26> FillerWords = { "mixamorig", "f", "m", "avg", "bip",
  "biped", "valvebiped", "cc", "base", "def", "org", "mch", "jnt", "joint", "bone", "bn", "b", "j",
  "skeleton", "sk", "dummy", "end", "nub", "site", "npc", "armature" };

constexpr std::array<std::string_view, 4> TwistWords = { "twist", "roll", "share", "helper" };

struct PartWord
{
  std::string_view Words;
  BodyPart Part;
};

// Joined part words of the common conventions and the part whose bone starts at that joint.
// Words that name other parts are listed as Other so that a side glued to them (`lfemur`,
// `rShldr` written `rshldr`) is still read.
constexpr std::array<PartWord, 52> PartWords = { {
  { "knee", BodyPart::Knee },
  { "leg", BodyPart::Knee },
  { "lowerleg", BodyPart::Knee },
  { "lowleg", BodyPart::Knee },
  { "shin", BodyPart::Knee },
  { "calf", BodyPart::Knee },
  { "tibia", BodyPart::Knee },
  { "crus", BodyPart::Knee },
  { "elbow", BodyPart::Elbow },
  { "forearm", BodyPart::Elbow },
  { "lowerarm", BodyPart::Elbow },
  { "lowarm", BodyPart::Elbow },
  { "radius", BodyPart::Elbow },
  { "neck", BodyPart::Neck },
  { "lowerneck", BodyPart::Neck },
  { "head", BodyPart::Head },
  { "upleg", BodyPart::Other },
  { "upperleg", BodyPart::Other },
  { "thigh", BodyPart::Other },
  { "hip", BodyPart::Other },
  { "hips", BodyPart::Other },
  { "femur", BodyPart::Other },
  { "ankle", BodyPart::Other },
  { "foot", BodyPart::Other },
  { "toe", BodyPart::Other },
  { "toes", BodyPart::Other },
  { "toebase", BodyPart::Other },
  { "ball", BodyPart::Other },
  { "pelvis", BodyPart::Other },
  { "root", BodyPart::Other },
  { "spine", BodyPart::Other },
  { "chest", BodyPart::Other },
  { "abdomen", BodyPart::Other },
  { "torso", BodyPart::Other },
  { "thorax", BodyPart::Other },
  { "clavicle", BodyPart::Other },
  { "collar", BodyPart::Other },
  { "shoulder", BodyPart::Other },
  { "shldr", BodyPart::Other },
  { "arm", BodyPart::Other },
  { "uparm", BodyPart::Other },
  { "upperarm", BodyPart::Other },
  { "humerus", BodyPart::Other },
  { "wrist", BodyPart::Other },
  { "hand", BodyPart::Other },
  { "fingers", BodyPart::Other },
  { "thumb", BodyPart::Other },
  { "index", BodyPart::Other },
  { "middle", BodyPart::Other },
  { "ring", BodyPart::Other },
  { "pinky", BodyPart::Other },
  { "eye", BodyPart::Other },
} };

const PartWord* FindPartWord(std::string_view words)
{
  for (const PartWord& entry : PartWords)
  {
    if (entry.Words == words)
    {
      return &entry;
    }
  }
  return nullptr;
}

template <std::size_t N>
bool IsOneOf(std::string_view word, const std::array<std::string_view, N>& list)
{
  return std::find(list.begin(), list.end(), word) != list.end();
}

BodySide SideOfWord(std::string_view word)
{
  if (word == "l" || word == "left" || word == "lft")
  {
    return BodySide::Left;
  }
  if (word == "r" || word == "right" || word == "rt" || word == "rgt")
  {
    return BodySide::Right;
  }
  return BodySide::None;
}
}

std::vector<std::string> NameWords(std::string_view name)
{
  const std::size_t separator = name.find_last_of(":|");
  if (separator != std::string_view::npos)
  {
    name.remove_prefix(separator + 1);
  }
  std::vector<std::string> words;
  std::string word;
  const auto flush = [&]
  {
    if (!word.empty())
    {
      words.push_back(word);
      word.clear();
    }
  };
  for (std::size_t i = 0; i < name.size(); ++i)
  {
    const char c = name[i];
    if (!IsAlphanumeric(c))
    {
      flush();
      continue;
    }
    if (i > 0 && IsAlphanumeric(name[i - 1]))
    {
      const char previous = name[i - 1];
      const bool caseRise = IsLower(previous) && IsUpper(c);
      // "LThigh": an upper-case run ends before the capital that starts a word.
      const bool runEnd =
        IsUpper(previous) && IsUpper(c) && i + 1 < name.size() && IsLower(name[i + 1]);
      const bool digitEdge = IsDigit(previous) != IsDigit(c);
      if (caseRise || runEnd || digitEdge)
      {
        flush();
      }
    }
    word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  flush();
  return words;
}

JointNameMeaning ReadJointName(std::string_view name)
{
  JointNameMeaning meaning;
  std::vector<std::string> partWords;
  for (const std::string& word : NameWords(name))
  {
    const BodySide side = SideOfWord(word);
    if (side != BodySide::None && meaning.Side == BodySide::None)
    {
      meaning.Side = side;
    }
    else if (IsOneOf(word, TwistWords))
    {
      meaning.Part = BodyPart::Twist;
    }
    else if (!IsDigit(word[0]) && !IsOneOf(word, FillerWords) && side == BodySide::None)
    {
      partWords.push_back(word);
    }
  }
  for (const std::string& word : partWords)
  {
    meaning.PartWords += word;
  }
  // A side glued to a part word: `lfemur`, `rhand`, `lshldr`.
  if (meaning.Side == BodySide::None && partWords.size() == 1 && !FindPartWord(meaning.PartWords) &&
    meaning.PartWords.size() > 1 && FindPartWord(std::string_view(meaning.PartWords).substr(1)))
  {
    meaning.Side = SideOfWord(meaning.PartWords.substr(0, 1));
    meaning.PartWords.erase(0, 1);
  }
  if (meaning.Part == BodyPart::Twist)
  {
    return meaning;
  }
  const PartWord* entry = FindPartWord(meaning.PartWords);
  meaning.Part = entry ? entry->Part : BodyPart::Other;
  return meaning;
}

std::string_view BodyPartName(BodyPart part)
{
  switch (part)
  {
    case BodyPart::Knee:
      return "knee";
    case BodyPart::Elbow:
      return "elbow";
    case BodyPart::Neck:
      return "neck";
    case BodyPart::Head:
      return "head";
    case BodyPart::Twist:
      return "twist";
    case BodyPart::Other:
      break;
  }
  return "other";
}

} // namespace mocap
