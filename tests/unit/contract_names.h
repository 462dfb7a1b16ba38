// The model contract's name tables as the tests pin them: the specific areas and parts every
// model carries (field data SpecificAreaNames / PartNames), in id order. Calibration files refer
// to areas by these names, so the order and spelling are part of the contract.
#pragma once

#include <string>
#include <vector>

namespace sfae::test
{
inline const std::vector<std::string>& contractAreaNames()
{
  static const std::vector<std::string> names = {"scalp",
                                                 "forehead",
                                                 "brow_l",
                                                 "brow_r",
                                                 "upper_lid_l",
                                                 "lower_lid_l",
                                                 "upper_lid_r",
                                                 "lower_lid_r",
                                                 "nose",
                                                 "cheek_l",
                                                 "cheek_r",
                                                 "nasolabial_inner_l",
                                                 "nasolabial_outer_l",
                                                 "nasolabial_inner_r",
                                                 "nasolabial_outer_r",
                                                 "upper_lip",
                                                 "lower_lip",
                                                 "lip_corner_l",
                                                 "lip_corner_r",
                                                 "chin",
                                                 "jaw_l",
                                                 "jaw_r",
                                                 "ear_l",
                                                 "ear_r",
                                                 "neck",
                                                 "eyeball_l",
                                                 "iris_l",
                                                 "pupil_l",
                                                 "eyeball_r",
                                                 "iris_r",
                                                 "pupil_r",
                                                 "teeth_upper",
                                                 "teeth_lower",
                                                 "tongue",
                                                 "cavity_upper",
                                                 "cavity_lower"};
  return names;
}

inline const std::vector<std::string>& contractPartNames()
{
  static const std::vector<std::string> names = {
      "skin", "eyeball_l", "eyeball_r", "teeth_upper", "teeth_lower", "tongue", "cavity"};
  return names;
}
} // namespace sfae::test
