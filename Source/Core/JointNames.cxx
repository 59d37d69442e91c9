// SPDX-License-Identifier: BSD-3-Clause
#include "Core/JointNames.h"

#include <algorithm>
#include <array>
#include <cstdint>

namespace mocap
{
namespace
{
// ASCII classes without the C locale's calls: names are read for every joint of every file.
bool IsLower(char c)
{
  return c >= 'a' && c <= 'z';
}
bool IsUpper(char c)
{
  return c >= 'A' && c <= 'Z';
}
bool IsDigit(char c)
{
  return c >= '0' && c <= '9';
}
bool IsAlphanumeric(char c)
{
  return IsLower(c) || IsUpper(c) || IsDigit(c);
}
char Lower(char c)
{
  return IsUpper(c) ? static_cast<char>(c - 'A' + 'a') : c;
}

// Calls `visit` with each lower-case word of the name (NameWords), without allocating.
template <typename Visit>
void ForEachWord(std::string_view name, Visit visit)
{
  for (std::size_t i = name.size(); i-- > 0;)
  {
    if (name[i] == ':' || name[i] == '|')
    {
      name.remove_prefix(i + 1);
      break;
    }
  }
  char word[64];
  std::size_t length = 0;
  const auto flush = [&]
  {
    if (length > 0)
    {
      visit(std::string_view(word, length));
      length = 0;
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
      if (caseRise || runEnd || digitEdge || length == sizeof(word))
      {
        flush();
      }
    }
    word[length++] = Lower(c);
  }
  flush();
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

/// What one word (or joined part words) is: a side, a filler, a twist marker or a part word.
struct WordMeaning
{
  BodySide Side = BodySide::None;
  bool Filler = false;
  bool Twist = false;
  const PartWord* Part = nullptr;
};

// An open-addressing table over FNV-1a hashes: the lookup runs for every word of every joint of
// every file, and a probe or two beats a search through a hundred words.
class WordTable
{
public:
  WordTable()
  {
    for (std::string_view left : { "l", "left", "lft" })
    {
      this->Add(left).Side = BodySide::Left;
    }
    for (std::string_view right : { "r", "right", "rt", "rgt" })
    {
      this->Add(right).Side = BodySide::Right;
    }
    for (std::string_view filler : FillerWords)
    {
      this->Add(filler).Filler = true;
    }
    for (std::string_view twist : TwistWords)
    {
      this->Add(twist).Twist = true;
    }
    for (const PartWord& part : PartWords)
    {
      this->Add(part.Words).Part = &part;
    }
  }

  const WordMeaning* Find(std::string_view word) const
  {
    for (std::size_t slot = Hash(word) & Mask;; slot = (slot + 1) & Mask)
    {
      if (this->Words[slot].empty())
      {
        return nullptr;
      }
      if (this->Words[slot] == word)
      {
        return &this->Meanings[slot];
      }
    }
  }

private:
  static constexpr std::size_t Mask = 511; // far more slots than words: short probes

  static std::uint32_t Hash(std::string_view word)
  {
    std::uint32_t hash = 2166136261u;
    for (char c : word)
    {
      hash = (hash ^ static_cast<unsigned char>(c)) * 16777619u;
    }
    return hash;
  }

  WordMeaning& Add(std::string_view word)
  {
    std::size_t slot = Hash(word) & Mask;
    while (!this->Words[slot].empty() && this->Words[slot] != word)
    {
      slot = (slot + 1) & Mask;
    }
    this->Words[slot] = word;
    return this->Meanings[slot];
  }

  std::array<std::string_view, Mask + 1> Words{};
  std::array<WordMeaning, Mask + 1> Meanings{};
};

const WordMeaning* LookUp(std::string_view word)
{
  static const WordTable table;
  return table.Find(word);
}

const PartWord* FindPartWord(std::string_view words)
{
  const WordMeaning* meaning = LookUp(words);
  return meaning ? meaning->Part : nullptr;
}
}

std::vector<std::string> NameWords(std::string_view name)
{
  std::vector<std::string> words;
  ForEachWord(name, [&](std::string_view word) { words.emplace_back(word); });
  return words;
}

JointNameMeaning ReadJointName(std::string_view name)
{
  JointNameMeaning meaning;
  int partWordCount = 0;
  ForEachWord(name,
    [&](std::string_view word)
    {
      const WordMeaning* kind = IsDigit(word[0]) ? nullptr : LookUp(word);
      const BodySide side = kind ? kind->Side : BodySide::None;
      if (side != BodySide::None && meaning.Side == BodySide::None)
      {
        meaning.Side = side;
      }
      else if (kind && kind->Twist)
      {
        meaning.Part = BodyPart::Twist;
      }
      else if (!IsDigit(word[0]) && !(kind && kind->Filler) && side == BodySide::None)
      {
        meaning.PartWords += word;
        ++partWordCount;
      }
    });
  // A side glued to a part word: `lfemur`, `rhand`, `lshldr`.
  const std::string_view words = meaning.PartWords;
  if (meaning.Side == BodySide::None && partWordCount == 1 && words.size() > 1 &&
    !FindPartWord(words) && FindPartWord(words.substr(1)))
  {
    meaning.Side = words[0] == 'l' ? BodySide::Left : BodySide::Right;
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
