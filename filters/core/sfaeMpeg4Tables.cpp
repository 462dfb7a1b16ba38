// The MPEG-4 FBA tables. Facts from ../shared/docs/mpeg4-fba.md (§3, §4, §6, §7, §8), which cites
// the implementations they come from. Decisions taken where the fact sheet marks a fact
// UNVERIFIED or sources disagree (each is pinned by tests/unit/test_mpeg4_tables.cpp):
//
//  D1 Directions follow the majority column of §4: +x is the face's own left, +y up, +z forward.
//     FAP 18 depress_chin moves up (candide dissents); FAP 15 shift_jaw is in MW.
//  D2 Rotations (23-26, 48-50) store their axis in `direction`: a positive value is a positive
//     right-hand rotation about it (§8, derived): pitch about +x (nods down), yaw about +y (turns
//     to the face's left, for both eyes), roll about +z (top moves to the face's right).
//  D3 Eyeball rotations are attached to the pupil centres 3.5/3.6 and head rotations to 7.1 (as
//     greta and vacademia do); tongue_roll acts on 6.3 and 6.4.
//  D4 Value ranges: translational FAPs use the intra range directly (the limits greta's editor
//     uses); FAPs in AU use intra range x QP, the largest value the default quantiser represents
//     (eyeball yaw 1200 x 128 = 153600 AU, also greta's figure). Unidirectional FAPs (3, 14, 41,
//     42, 47) range from 0. The decoder accepts any finite value; the range is for sliders and
//     for flagging unusual values.
//  D5 lift_l/r_cheek: visage's range (600) over greta's (900).
//  D8 tongue_roll is an angle in AU (1e-5 rad) like the other rotations: visage's header says so
//     ("the unit for rotation in 1e-5 rad"), and so do the fact sheet's §4 and §8. Its D4 range
//     would be 1080 x QP 512 = 552960 AU, 5.5 rad: the quantiser's limit, not a pose (the
//     tongue's borders would turn through 317 degrees, into the tongue). greta's editor gives
//     +-300, but in its own tongue units ("it is not normalized"; 0.003 rad read in AU). So its
//     typical range is 0..pi/2 (157080 AU): the borders turned up to vertical, the deepest U a
//     tongue makes. A file may still send more (the decoder reads any finite value); the range
//     is for the sliders, the out-of-range warning colour and the test poses.
//  D6 10.7 is the face's left lower ear-lobe contact point and 10.8 the right one, following the
//     odd = left pattern of every other pair (candide assigns them the other way round).
//  D7 FP descriptions of 6.x, 9.8-9.11 and 10.1-10.6 are our wording (not checked against the
//     primary text).
#include "sfaeMpeg4Tables.h"

#include <algorithm>
#include <stdexcept>

namespace sfae
{
namespace
{
constexpr Vec3 kDown{0, -1, 0}, kUp{0, 1, 0}, kLeft{1, 0, 0}, kRight{-1, 0, 0}, kForward{0, 0, 1};
constexpr Vec3 kNone{0, 0, 0};
constexpr Vec3 kAxisX{1, 0, 0}, kAxisY{0, 1, 0}, kAxisZ{0, 0, 1};

using U = FapUnit;
using K = FapKind;

// D4: the typical range of a FAP's value.
constexpr FapInfo make(int n, std::string_view name, std::string_view desc, int grp, U unit,
                       bool bi, std::string_view motion, Vec3 dir, K kind, int fp1, int fp2, int qp,
                       int irange, int prange)
{
  const double span = unit == U::AU ? double(irange) * qp : double(irange);
  return FapInfo{n,    name, desc, grp, unit,   bi,     motion,           dir,
                 kind, fp1,  fp2,  qp,  irange, prange, bi ? -span : 0.0, span};
}

constexpr bool B = true, Un = false;

// D8: tongue_roll's typical maximum, pi/2 rad in whole AU.
constexpr double kTongueRollMax = 157080;
constexpr FapInfo withMax(FapInfo f, double max)
{
  f.maxValue = max;
  f.minValue = f.bidirectional ? -max : 0.0;
  return f;
}

const std::array<FapInfo, kNumFaps> kFaps = {{
    {1, "viseme", "blend of two visemes (record: select1, select2, blend, def)", 1, U::None, false,
     "na", kNone, K::HighLevel, 0, 0, 1, 0, 0, 0, 0},
    {2, "expression",
     "blend of two expressions (record: select1, intensity1, select2, intensity2, "
     "init_face, def)",
     1, U::None, false, "na", kNone, K::HighLevel, 0, 0, 1, 0, 0, 0, 0},
    make(3, "open_jaw", "vertical jaw displacement (does not affect mouth opening)", 2, U::MNS, Un,
         "down", kDown, K::Translation, 201, 0, 4, 1080, 360),
    make(4, "lower_t_midlip", "vertical displacement, middle of inner upper lip", 2, U::MNS, B,
         "down", kDown, K::Translation, 202, 0, 2, 600, 180),
    make(5, "raise_b_midlip", "vertical displacement, middle of inner lower lip", 2, U::MNS, B,
         "up", kUp, K::Translation, 203, 0, 2, 1860, 600),
    make(6, "stretch_l_cornerlip", "horizontal displacement, left inner lip corner", 2, U::MW, B,
         "left", kLeft, K::Translation, 204, 0, 2, 600, 180),
    make(7, "stretch_r_cornerlip", "horizontal displacement, right inner lip corner", 2, U::MW, B,
         "right", kRight, K::Translation, 205, 0, 2, 600, 180),
    make(8, "lower_t_lip_lm",
         "vertical displacement, inner upper lip between left corner and middle", 2, U::MNS, B,
         "down", kDown, K::Translation, 206, 0, 2, 600, 180),
    make(9, "lower_t_lip_rm",
         "vertical displacement, inner upper lip between right corner and middle", 2, U::MNS, B,
         "down", kDown, K::Translation, 207, 0, 2, 600, 180),
    make(10, "raise_b_lip_lm",
         "vertical displacement, inner lower lip between left corner and middle", 2, U::MNS, B,
         "up", kUp, K::Translation, 208, 0, 2, 1860, 600),
    make(11, "raise_b_lip_rm",
         "vertical displacement, inner lower lip between right corner and middle", 2, U::MNS, B,
         "up", kUp, K::Translation, 209, 0, 2, 1860, 600),
    make(12, "raise_l_cornerlip", "vertical displacement, left inner lip corner", 2, U::MNS, B,
         "up", kUp, K::Translation, 204, 0, 2, 600, 180),
    make(13, "raise_r_cornerlip", "vertical displacement, right inner lip corner", 2, U::MNS, B,
         "up", kUp, K::Translation, 205, 0, 2, 600, 180),
    make(14, "thrust_jaw", "depth displacement of the jaw", 2, U::MNS, Un, "forward", kForward,
         K::Translation, 201, 0, 1, 600, 180),
    make(15, "shift_jaw", "side-to-side displacement of the jaw", 2, U::MW, B, "right", kRight,
         K::Translation, 201, 0, 1, 1080, 360),
    make(16, "push_b_lip", "depth displacement, middle of lower lip", 2, U::MNS, B, "forward",
         kForward, K::Translation, 203, 0, 1, 1080, 360),
    make(17, "push_t_lip", "depth displacement, middle of upper lip", 2, U::MNS, B, "forward",
         kForward, K::Translation, 202, 0, 1, 1080, 360),
    make(18, "depress_chin", "upward, compressing movement of the chin", 2, U::MNS, B, "up", kUp,
         K::Translation, 210, 0, 1, 420, 180),
    make(19, "close_t_l_eyelid", "vertical displacement, top left eyelid", 3, U::IRISD, B, "down",
         kDown, K::Translation, 301, 0, 1, 1080, 600),
    make(20, "close_t_r_eyelid", "vertical displacement, top right eyelid", 3, U::IRISD, B, "down",
         kDown, K::Translation, 302, 0, 1, 1080, 600),
    make(21, "close_b_l_eyelid", "vertical displacement, bottom left eyelid", 3, U::IRISD, B, "up",
         kUp, K::Translation, 303, 0, 1, 600, 240),
    make(22, "close_b_r_eyelid", "vertical displacement, bottom right eyelid", 3, U::IRISD, B, "up",
         kUp, K::Translation, 304, 0, 1, 600, 240),
    make(23, "yaw_l_eyeball", "horizontal orientation of the left eyeball", 3, U::AU, B, "left",
         kAxisY, K::Rotation, 305, 0, 128, 1200, 420),
    make(24, "yaw_r_eyeball", "horizontal orientation of the right eyeball", 3, U::AU, B, "left",
         kAxisY, K::Rotation, 306, 0, 128, 1200, 420),
    make(25, "pitch_l_eyeball", "vertical orientation of the left eyeball", 3, U::AU, B, "down",
         kAxisX, K::Rotation, 305, 0, 128, 900, 300),
    make(26, "pitch_r_eyeball", "vertical orientation of the right eyeball", 3, U::AU, B, "down",
         kAxisX, K::Rotation, 306, 0, 128, 900, 300),
    make(27, "thrust_l_eyeball", "depth displacement of the left eyeball", 3, U::ES, B, "forward",
         kForward, K::Translation, 305, 0, 1, 600, 180),
    make(28, "thrust_r_eyeball", "depth displacement of the right eyeball", 3, U::ES, B, "forward",
         kForward, K::Translation, 306, 0, 1, 600, 180),
    make(29, "dilate_l_pupil", "dilation of the left pupil", 3, U::IRISD, B, "growing", kNone,
         K::Dilation, 305, 0, 1, 420, 120),
    make(30, "dilate_r_pupil", "dilation of the right pupil", 3, U::IRISD, B, "growing", kNone,
         K::Dilation, 306, 0, 1, 420, 120),
    make(31, "raise_l_i_eyebrow", "vertical displacement, left inner eyebrow", 4, U::ENS, B, "up",
         kUp, K::Translation, 401, 0, 2, 900, 360),
    make(32, "raise_r_i_eyebrow", "vertical displacement, right inner eyebrow", 4, U::ENS, B, "up",
         kUp, K::Translation, 402, 0, 2, 900, 360),
    make(33, "raise_l_m_eyebrow", "vertical displacement, left middle eyebrow", 4, U::ENS, B, "up",
         kUp, K::Translation, 403, 0, 2, 900, 360),
    make(34, "raise_r_m_eyebrow", "vertical displacement, right middle eyebrow", 4, U::ENS, B, "up",
         kUp, K::Translation, 404, 0, 2, 900, 360),
    make(35, "raise_l_o_eyebrow", "vertical displacement, left outer eyebrow", 4, U::ENS, B, "up",
         kUp, K::Translation, 405, 0, 2, 900, 360),
    make(36, "raise_r_o_eyebrow", "vertical displacement, right outer eyebrow", 4, U::ENS, B, "up",
         kUp, K::Translation, 406, 0, 2, 900, 360),
    make(37, "squeeze_l_eyebrow",
         "horizontal displacement of the left eyebrow, towards the midline", 4, U::ES, B, "right",
         kRight, K::Translation, 401, 0, 1, 900, 300),
    make(38, "squeeze_r_eyebrow",
         "horizontal displacement of the right eyebrow, towards the midline", 4, U::ES, B, "left",
         kLeft, K::Translation, 402, 0, 1, 900, 300),
    make(39, "puff_l_cheek", "horizontal displacement, left cheek", 5, U::ES, B, "left", kLeft,
         K::Translation, 501, 0, 2, 900, 300),
    make(40, "puff_r_cheek", "horizontal displacement, right cheek", 5, U::ES, B, "right", kRight,
         K::Translation, 502, 0, 2, 900, 300),
    make(41, "lift_l_cheek", "vertical displacement, left cheek", 5, U::ENS, Un, "up", kUp,
         K::Translation, 503, 0, 2, 600, 180),
    make(42, "lift_r_cheek", "vertical displacement, right cheek", 5, U::ENS, Un, "up", kUp,
         K::Translation, 504, 0, 2, 600, 180),
    make(43, "shift_tongue_tip", "horizontal displacement, tongue tip", 6, U::MW, B, "right",
         kRight, K::Translation, 601, 0, 1, 1080, 420),
    make(44, "raise_tongue_tip", "vertical displacement, tongue tip", 6, U::MNS, B, "up", kUp,
         K::Translation, 601, 0, 1, 1080, 420),
    make(45, "thrust_tongue_tip", "depth displacement, tongue tip", 6, U::MW, B, "forward",
         kForward, K::Translation, 601, 0, 1, 1080, 420),
    make(46, "raise_tongue", "vertical displacement, tongue body", 6, U::MNS, B, "up", kUp,
         K::Translation, 602, 0, 1, 1080, 420),
    withMax(make(47, "tongue_roll", "rolling of the tongue into a U shape", 6, U::AU, Un,
                 "concave upward", kAxisZ, K::TongueRoll, 603, 604, 512, 1080, 420),
            kTongueRollMax),
    make(48, "head_pitch", "head pitch angle about the top of the spine", 7, U::AU, B, "down",
         kAxisX, K::Rotation, 701, 0, 170, 1860, 600),
    make(49, "head_yaw", "head yaw angle about the top of the spine", 7, U::AU, B, "left", kAxisY,
         K::Rotation, 701, 0, 170, 1860, 600),
    make(50, "head_roll", "head roll angle about the top of the spine", 7, U::AU, B, "right",
         kAxisZ, K::Rotation, 701, 0, 170, 1860, 600),
    make(51, "lower_t_midlip_o", "vertical displacement, middle of outer upper lip", 8, U::MNS, B,
         "down", kDown, K::Translation, 801, 0, 2, 600, 180),
    make(52, "raise_b_midlip_o", "vertical displacement, middle of outer lower lip", 8, U::MNS, B,
         "up", kUp, K::Translation, 802, 0, 2, 1860, 600),
    make(53, "stretch_l_cornerlip_o", "horizontal displacement, left outer lip corner", 8, U::MW, B,
         "left", kLeft, K::Translation, 803, 0, 2, 600, 180),
    make(54, "stretch_r_cornerlip_o", "horizontal displacement, right outer lip corner", 8, U::MW,
         B, "right", kRight, K::Translation, 804, 0, 2, 600, 180),
    make(55, "lower_t_lip_lm_o",
         "vertical displacement, outer upper lip between left corner and middle", 8, U::MNS, B,
         "down", kDown, K::Translation, 805, 0, 2, 600, 180),
    make(56, "lower_t_lip_rm_o",
         "vertical displacement, outer upper lip between right corner and middle", 8, U::MNS, B,
         "down", kDown, K::Translation, 806, 0, 2, 600, 180),
    make(57, "raise_b_lip_lm_o",
         "vertical displacement, outer lower lip between left corner and middle", 8, U::MNS, B,
         "up", kUp, K::Translation, 807, 0, 2, 1860, 600),
    make(58, "raise_b_lip_rm_o",
         "vertical displacement, outer lower lip between right corner and middle", 8, U::MNS, B,
         "up", kUp, K::Translation, 808, 0, 2, 1860, 600),
    make(59, "raise_l_cornerlip_o", "vertical displacement, left outer lip corner", 8, U::MNS, B,
         "up", kUp, K::Translation, 803, 0, 2, 600, 180),
    make(60, "raise_r_cornerlip_o", "vertical displacement, right outer lip corner", 8, U::MNS, B,
         "up", kUp, K::Translation, 804, 0, 2, 600, 180),
    make(61, "stretch_l_nose", "horizontal displacement, left side of nose", 9, U::ENS, B, "left",
         kLeft, K::Translation, 901, 0, 1, 540, 120),
    make(62, "stretch_r_nose", "horizontal displacement, right side of nose", 9, U::ENS, B, "right",
         kRight, K::Translation, 902, 0, 1, 540, 120),
    make(63, "raise_nose", "vertical displacement, nose tip", 9, U::ENS, B, "up", kUp,
         K::Translation, 903, 0, 1, 680, 180),
    make(64, "bend_nose", "horizontal displacement, nose tip", 9, U::ENS, B, "right", kRight,
         K::Translation, 903, 0, 1, 900, 180),
    make(65, "raise_l_ear", "vertical displacement, left ear", 10, U::ENS, B, "up", kUp,
         K::Translation, 1001, 0, 1, 900, 240),
    make(66, "raise_r_ear", "vertical displacement, right ear", 10, U::ENS, B, "up", kUp,
         K::Translation, 1002, 0, 1, 900, 240),
    make(67, "pull_l_ear", "horizontal displacement, left ear", 10, U::ENS, B, "left", kLeft,
         K::Translation, 1003, 0, 1, 900, 300),
    make(68, "pull_r_ear", "horizontal displacement, right ear", 10, U::ENS, B, "right", kRight,
         K::Translation, 1004, 0, 1, 900, 300),
}};

const std::array<FeaturePointInfo, kNumFeaturePoints> kFeaturePoints = {{
    {201, "bottom of the chin", 'M'},
    {202, "middle point of inner upper lip contour", 'M'},
    {203, "middle point of inner lower lip contour", 'M'},
    {204, "left corner of inner lip contour", 'L'},
    {205, "right corner of inner lip contour", 'R'},
    {206, "midpoint between 2.2 and 2.4 on the inner upper lip contour", 'L'},
    {207, "midpoint between 2.2 and 2.5 on the inner upper lip contour", 'R'},
    {208, "midpoint between 2.3 and 2.4 on the inner lower lip contour", 'L'},
    {209, "midpoint between 2.3 and 2.5 on the inner lower lip contour", 'R'},
    {210, "chin boss", 'M'},
    {211, "chin left corner", 'L'},
    {212, "chin right corner", 'R'},
    {213, "left corner of jaw bone", 'L'},
    {214, "right corner of jaw bone", 'R'},
    {301, "center of upper inner left eyelid", 'L'},
    {302, "center of upper inner right eyelid", 'R'},
    {303, "center of lower inner left eyelid", 'L'},
    {304, "center of lower inner right eyelid", 'R'},
    {305, "center of the pupil of the left eye", 'L'},
    {306, "center of the pupil of the right eye", 'R'},
    {307, "outer corner of the left eye", 'L'},
    {308, "inner corner of the right eye", 'R'},
    {309, "center of lower outer left eyelid", 'L'},
    {310, "center of lower outer right eyelid", 'R'},
    {311, "inner corner of the left eye", 'L'},
    {312, "outer corner of the right eye", 'R'},
    {313, "center of upper outer left eyelid", 'L'},
    {314, "center of upper outer right eyelid", 'R'},
    {401, "inner corner of the left eyebrow", 'L'},
    {402, "inner corner of the right eyebrow", 'R'},
    {403, "uppermost point of the left eyebrow", 'L'},
    {404, "uppermost point of the right eyebrow", 'R'},
    {405, "outer corner of the left eyebrow", 'L'},
    {406, "outer corner of the right eyebrow", 'R'},
    {501, "center of the left cheek", 'L'},
    {502, "center of the right cheek", 'R'},
    {503, "left cheek bone", 'L'},
    {504, "right cheek bone", 'R'},
    {601, "tip of the tongue", 'M'},
    {602, "center of the tongue body", 'M'},
    {603, "left border of the tongue", 'L'},
    {604, "right border of the tongue", 'R'},
    {701, "top of the spine (centre of head rotation)", 'M'},
    {801, "middle point of outer upper lip contour", 'M'},
    {802, "middle point of outer lower lip contour", 'M'},
    {803, "left corner of outer lip contour", 'L'},
    {804, "right corner of outer lip contour", 'R'},
    {805, "midpoint between 8.3 and 8.1 on the outer upper lip contour", 'L'},
    {806, "midpoint between 8.4 and 8.1 on the outer upper lip contour", 'R'},
    {807, "midpoint between 8.3 and 8.2 on the outer lower lip contour", 'L'},
    {808, "midpoint between 8.4 and 8.2 on the outer lower lip contour", 'R'},
    {809, "right high point of Cupid's bow", 'R'},
    {810, "left high point of Cupid's bow", 'L'},
    {901, "left nostril border", 'L'},
    {902, "right nostril border", 'R'},
    {903, "nose tip", 'M'},
    {904, "bottom right edge of nose", 'R'},
    {905, "bottom left edge of nose", 'L'},
    {906, "right upper edge of nose bone", 'R'},
    {907, "left upper edge of nose bone", 'L'},
    {908, "top of the upper teeth", 'M'},
    {909, "bottom of the lower teeth", 'M'},
    {910, "bottom of the upper teeth", 'M'},
    {911, "top of the lower teeth", 'M'},
    {912, "middle lower edge of nose bone", 'M'},
    {913, "left lower edge of nose bone", 'L'},
    {914, "right lower edge of nose bone", 'R'},
    {915, "bottom middle edge of nose", 'M'},
    {1001, "top of the left ear", 'L'},
    {1002, "top of the right ear", 'R'},
    {1003, "back of the left ear", 'L'},
    {1004, "back of the right ear", 'R'},
    {1005, "bottom of the left ear lobe", 'L'},
    {1006, "bottom of the right ear lobe", 'R'},
    {1007, "lower contact point between left ear lobe and face", 'L'},
    {1008, "lower contact point between right ear lobe and face", 'R'},
    {1009, "upper contact point between left ear and face", 'L'},
    {1010, "upper contact point between right ear and face", 'R'},
    {1101, "middle border between hair and forehead", 'M'},
    {1102, "right border between hair and forehead", 'R'},
    {1103, "left border between hair and forehead", 'L'},
    {1104, "top of skull", 'M'},
    {1105, "hair thickness over 11.4", 'M'},
    {1106, "back of skull", 'M'},
}};

const std::array<FapGroupInfo, kNumFapGroups> kGroups = {{
    {1, 1, 2, "visemes and expressions"},
    {2, 3, 16, "jaw, chin, inner lips, lip corners"},
    {3, 19, 12, "eyeballs, pupils, eyelids"},
    {4, 31, 8, "eyebrows"},
    {5, 39, 4, "cheeks"},
    {6, 43, 5, "tongue"},
    {7, 48, 3, "head rotation"},
    {8, 51, 10, "outer lips"},
    {9, 61, 4, "nose"},
    {10, 65, 4, "ears"},
}};

const std::array<NamedCode, kNumVisemes> kVisemes = {{
    {0, "sil", "none (neutral face, silence)"},
    {1, "PP", "p, b, m as in put, bed, mill"},
    {2, "FF", "f, v as in far, voice"},
    {3, "TH", "dental fricatives as in think, that"},
    {4, "DD", "t, d as in tip, doll"},
    {5, "kk", "k, g as in call, gas"},
    {6, "CH", "tS, dZ, S as in chair, join, she"},
    {7, "SS", "s, z as in sir, zeal"},
    {8, "nn", "n, l as in lot, not"},
    {9, "RR", "r as in red"},
    {10, "aa", "A: as in car"},
    {11, "E", "e as in bed"},
    {12, "ih", "I as in tip"},
    {13, "oh", "Q as in top"},
    {14, "ou", "U as in book"},
}};

const std::array<NamedCode, kNumExpressions> kExpressions = {{
    {0, "neutral", "no expression"},
    {1, "joy", "eyebrows relaxed, mouth open with the corners pulled back towards the ears"},
    {2, "sadness", "inner eyebrows bent upward, eyes slightly closed, mouth relaxed"},
    {3, "anger", "inner eyebrows pulled down and together, eyes wide open, lips pressed"},
    {4, "fear", "eyebrows raised and pulled together, inner eyebrows bent upward, eyes tense"},
    {5, "disgust", "eyebrows and eyelids relaxed, upper lip raised and curled"},
    {6, "surprise", "eyebrows raised, upper eyelids wide open, jaw opened"},
}};

// Left/right FAP pairs (fact sheet §9.3).
constexpr std::array<std::pair<int, int>, 23> kMirrorFaps = {{
    {6, 7},   {8, 9},   {10, 11}, {12, 13}, {19, 20}, {21, 22}, {23, 24}, {25, 26},
    {27, 28}, {29, 30}, {31, 32}, {33, 34}, {35, 36}, {37, 38}, {39, 40}, {41, 42},
    {53, 54}, {55, 56}, {57, 58}, {59, 60}, {61, 62}, {65, 66}, {67, 68},
}};

// Left/right FP pairs that do not follow the "odd index = left, next = right" rule.
constexpr std::array<std::pair<int, int>, 10> kMirrorFpsIrregular = {{
    {206, 207},
    {208, 209}, // inner lip midpoints
    {307, 312},
    {311, 308}, // eye corners: 3.7 left outer <-> 3.12 right outer, 3.11 <-> 3.8
    {805, 806},
    {807, 808},
    {810, 809}, // Cupid's bow: 8.10 is the left one
    {905, 904},
    {907, 906},   // nose edges: 9.5 left <-> 9.4 right, 9.7 <-> 9.6
    {1103, 1102}, // hairline borders
}};
} // namespace

const std::array<FapInfo, kNumFaps>& fapTable()
{
  return kFaps;
}
const std::array<FeaturePointInfo, kNumFeaturePoints>& featurePointTable()
{
  return kFeaturePoints;
}
const std::array<FapGroupInfo, kNumFapGroups>& fapGroupTable()
{
  return kGroups;
}
const std::array<NamedCode, kNumVisemes>& visemeTable()
{
  return kVisemes;
}
const std::array<NamedCode, kNumExpressions>& expressionTable()
{
  return kExpressions;
}

const FapInfo& fap(int number)
{
  if (number < 1 || number > kNumFaps)
    throw std::out_of_range("FAP number " + std::to_string(number) + " is not in 1..68");
  return kFaps[number - 1];
}

std::optional<int> fapByName(std::string_view name)
{
  for (const auto& f : kFaps)
    if (f.name == name) return f.number;
  return std::nullopt;
}

std::optional<int> visemeByName(std::string_view name)
{
  for (const NamedCode& v : visemeTable())
    if (v.name == name) return v.code;
  return std::nullopt;
}

std::optional<int> expressionByName(std::string_view name)
{
  for (const NamedCode& e : expressionTable())
    if (e.name == name) return e.code;
  return std::nullopt;
}

const FeaturePointInfo* featurePoint(int code)
{
  for (const auto& p : kFeaturePoints)
    if (p.code == code) return &p;
  return nullptr;
}

std::optional<int> parseFeaturePoint(std::string_view text)
{
  const auto dot = text.find('.');
  if (dot == std::string_view::npos || dot == 0 || dot + 1 >= text.size()) return std::nullopt;
  int group = 0, index = 0;
  for (size_t i = 0; i < text.size(); ++i)
  {
    if (i == dot) continue;
    if (text[i] < '0' || text[i] > '9') return std::nullopt;
    int& target = i < dot ? group : index;
    target = target * 10 + (text[i] - '0');
    if (target > 99) return std::nullopt;
  }
  const int code = fpCode(group, index);
  if (!featurePoint(code)) return std::nullopt;
  return code;
}

std::string featurePointName(int code)
{
  return std::to_string(fpGroup(code)) + "." + std::to_string(fpIndex(code));
}

bool isMovedByFap(int code)
{
  return std::any_of(kFaps.begin(), kFaps.end(),
                     [code](const FapInfo& f)
                     { return f.featurePoint == code || f.featurePoint2 == code; });
}

int mirrorFap(int number)
{
  for (const auto& [l, r] : kMirrorFaps)
  {
    if (l == number) return r;
    if (r == number) return l;
  }
  return number;
}

double mirrorFapValue(int number, double value)
{
  const FapInfo& from = fap(number);
  const FapInfo& to = fap(mirrorFap(number));
  // A displacement reflects as (-x, y, z); a rotation's axis is a pseudo-vector: (x, -y, -z).
  const bool axis = from.kind == FapKind::Rotation || from.kind == FapKind::TongueRoll;
  const Vec3 d = from.direction;
  const Vec3 m = axis ? Vec3{d.x, -d.y, -d.z} : Vec3{-d.x, d.y, d.z};
  const double along = m.x * to.direction.x + m.y * to.direction.y + m.z * to.direction.z;
  return along < 0 ? -value : value;
}

int mirrorFeaturePoint(int code)
{
  for (const auto& [l, r] : kMirrorFpsIrregular)
  {
    if (l == code) return r;
    if (r == code) return l;
  }
  const FeaturePointInfo* p = featurePoint(code);
  if (!p || p->side == 'M') return code;
  // Regular pairs: the left point has the odd index, its right twin the next one.
  return p->side == 'L' ? code + 1 : code - 1;
}

std::string_view unitName(FapUnit unit)
{
  switch (unit)
  {
  case FapUnit::IRISD:
    return "IRISD";
  case FapUnit::ES:
    return "ES";
  case FapUnit::ENS:
    return "ENS";
  case FapUnit::MNS:
    return "MNS";
  case FapUnit::MW:
    return "MW";
  case FapUnit::AU:
    return "AU";
  case FapUnit::None:
    break;
  }
  return "na";
}

} // namespace sfae
