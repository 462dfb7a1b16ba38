#include "sfaePhonemeTrack.h"

namespace sfae::speech
{

const char* phonemeSetName(PhonemeSet set)
{
  switch (set)
  {
  case PhonemeSet::Ipa:
    return "ipa";
  case PhonemeSet::Sampa:
    return "sampa";
  case PhonemeSet::Rhubarb:
    return "rhubarb";
  case PhonemeSet::Viseme:
    return "viseme";
  }
  // Only a value cast from an integer outside the enumeration gets here.
  return "unknown";
}

} // namespace sfae::speech
