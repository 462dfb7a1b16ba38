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
  return "ipa";
}
} // namespace sfae::speech
