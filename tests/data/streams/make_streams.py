#!/usr/bin/env python3
"""Writes the fold-detector corpus: .fap 2.1 streams with the magnitudes real streams from other
MPEG-4 players carry (docs: Xface joy open_jaw -6..315, raise_b_midlip -368..76, eyeball yaw
-1085..301 AU, pitch -2520..0 AU, head pitch 0..1414 AU, head roll -3622..0 AU; VREng close_t
-500..1080, head yaw -46594..56298 AU; a fear frame with open_jaw 713 and the lower lip at -870).
Each stream moves between key frames with a smooth ease; run it again to regenerate the files.
"""
import math
import os

FPS = 25
HERE = os.path.dirname(os.path.abspath(__file__))

NAMES = ("viseme expression open_jaw lower_t_midlip raise_b_midlip stretch_l_cornerlip "
         "stretch_r_cornerlip lower_t_lip_lm lower_t_lip_rm raise_b_lip_lm raise_b_lip_rm "
         "raise_l_cornerlip raise_r_cornerlip thrust_jaw shift_jaw push_b_lip push_t_lip "
         "depress_chin close_t_l_eyelid close_t_r_eyelid close_b_l_eyelid close_b_r_eyelid "
         "yaw_l_eyeball yaw_r_eyeball pitch_l_eyeball pitch_r_eyeball thrust_l_eyeball "
         "thrust_r_eyeball dilate_l_pupil dilate_r_pupil raise_l_i_eyebrow raise_r_i_eyebrow "
         "raise_l_m_eyebrow raise_r_m_eyebrow raise_l_o_eyebrow raise_r_o_eyebrow "
         "squeeze_l_eyebrow squeeze_r_eyebrow puff_l_cheek puff_r_cheek lift_l_cheek "
         "lift_r_cheek shift_tongue_tip raise_tongue_tip thrust_tongue_tip raise_tongue "
         "tongue_roll head_pitch head_yaw head_roll lower_t_midlip_o raise_b_midlip_o "
         "stretch_l_cornerlip_o stretch_r_cornerlip_o lower_t_lip_lm_o lower_t_lip_rm_o "
         "raise_b_lip_lm_o raise_b_lip_rm_o raise_l_cornerlip_o raise_r_cornerlip_o "
         "stretch_l_nose stretch_r_nose raise_nose bend_nose raise_l_ear raise_r_ear "
         "pull_l_ear pull_r_ear").split()
NUMBER = {n: i + 1 for i, n in enumerate(NAMES)}


def both(name_l, value):
    """A left/right pair ('_l_' in the name) set to the same value."""
    return {name_l: value, name_l.replace("_l_", "_r_"): value}


def lower_lip(v):
    return {n: v for n in ("raise_b_midlip", "raise_b_lip_lm", "raise_b_lip_rm",
                           "raise_b_midlip_o", "raise_b_lip_lm_o", "raise_b_lip_rm_o")}


def upper_lip(v):
    return {n: v for n in ("lower_t_midlip", "lower_t_lip_lm", "lower_t_lip_rm",
                           "lower_t_midlip_o", "lower_t_lip_lm_o", "lower_t_lip_rm_o")}


def corners(stretch, raise_):
    d = {}
    for s in ("l", "r"):
        d[f"stretch_{s}_cornerlip"] = stretch
        d[f"stretch_{s}_cornerlip_o"] = stretch
        d[f"raise_{s}_cornerlip"] = raise_
        d[f"raise_{s}_cornerlip_o"] = raise_
    return d


def merge(*ds):
    out = {}
    for d in ds:
        out.update(d)
    return out


def write(name, comment, keys, seconds_per_key=0.4):
    """keys: list of {FAP name: value}; every FAP of any key is sent in every frame."""
    used = sorted({NUMBER[n] for k in keys for n in k})
    per = max(1, round(seconds_per_key * FPS))
    frames = []
    for a, b in zip(keys, keys[1:]):
        for i in range(per):
            t = i / per
            e = 0.5 - 0.5 * math.cos(math.pi * t)
            frames.append({f: (1 - e) * a.get(NAMES[f - 1], 0) + e * b.get(NAMES[f - 1], 0)
                           for f in used})
    frames.append({f: keys[-1].get(NAMES[f - 1], 0) for f in used})
    path = os.path.join(HERE, name)
    with open(path, "w") as out:
        out.write(f"# {comment}\n# Written by make_streams.py (fold-detector corpus).\n")
        out.write(f"2.1 {name} {FPS} {len(frames)}\n")
        mask = " ".join("1" if n in used else "0" for n in range(1, 69))
        for i, fr in enumerate(frames):
            out.write(mask + "\n")
            out.write(str(i) + " " + " ".join(str(int(round(fr[f]))) for f in used) + "\n")


N = {}
write("fold_jaw_lips.fap", "jaw with lips: a fear frame (jaw 713, lower lip -870), jaw alone, "
      "open vowels and a wide scream",
      [N, merge({"open_jaw": 713}, lower_lip(-870)), merge({"open_jaw": 700}),
       merge({"open_jaw": 1000}, lower_lip(-1100), upper_lip(-150)), N,
       merge({"open_jaw": 315}, lower_lip(-368)), merge({"open_jaw": 315}, lower_lip(76)), N])
write("fold_smile.fap", "smiles: Xface joy and stronger, with cheeks; the last key goes past the "
      "anatomical limits (600 on every corner FAP), which saturate",
      [N, merge(corners(100, 300), {"open_jaw": 150}, lower_lip(-150)),
       merge(corners(200, 500), both("lift_l_cheek", 200), {"open_jaw": 315}, lower_lip(-368)),
       merge(corners(250, 550), both("lift_l_cheek", 250), both("close_b_l_eyelid", 150)),
       merge(corners(-200, -400), {"depress_chin": 300}),
       merge(corners(-250, 200), both("puff_l_cheek", 400)),
       merge(corners(600, 600), both("lift_l_cheek", 600)), N])
write("fold_blink.fap", "blinks: VREng eyelids (close_t -500..1080) with the lower lids",
      [N, both("close_t_l_eyelid", 1080), both("close_t_l_eyelid", -500),
       merge(both("close_t_l_eyelid", 1080), both("close_b_l_eyelid", 300)),
       merge(both("close_t_l_eyelid", 500), both("close_b_l_eyelid", -300)),
       merge(both("close_t_l_eyelid", 1080), both("close_b_l_eyelid", 600)), N], 0.2)
write("fold_brows.fap", "brow raises, frowns and squeezes, up to 2 cm; the last key sends the "
      "table's 900 (4 cm), which saturates at the anatomical limits",
      [N, merge(both("raise_l_i_eyebrow", 200), both("raise_l_m_eyebrow", 200),
                both("raise_l_o_eyebrow", 200)),
       merge(both("raise_l_i_eyebrow", 450), both("raise_l_m_eyebrow", 450),
             both("raise_l_o_eyebrow", 400)),
       merge(both("raise_l_i_eyebrow", -250), both("squeeze_l_eyebrow", 150)),
       merge(both("raise_l_i_eyebrow", 400), both("raise_l_o_eyebrow", -200)),
       merge(both("raise_l_i_eyebrow", -300), both("raise_l_m_eyebrow", -250),
             both("raise_l_o_eyebrow", -200), both("squeeze_l_eyebrow", 150)),
       merge(both("raise_l_i_eyebrow", 900), both("raise_l_m_eyebrow", 900),
             both("raise_l_o_eyebrow", 900)), N])
write("fold_head_eyes.fap", "head turns and gaze (Xface joy and VREng jag magnitudes)",
      [N, {"head_pitch": 1414, "head_roll": -3622, "yaw_l_eyeball": -1085,
           "yaw_r_eyeball": -1085, "pitch_l_eyeball": -2520, "pitch_r_eyeball": -2520},
       {"head_yaw": 56298, "yaw_l_eyeball": 301, "yaw_r_eyeball": 301},
       {"head_yaw": -46594, "head_pitch": -20000, "pitch_l_eyeball": 20000,
        "pitch_r_eyeball": 20000},
       merge({"head_roll": 30000, "open_jaw": 300}, lower_lip(-300), both("close_t_l_eyelid", 500)),
       N])
write("fold_speech.fap", "speech-like: open vowels, bilabial closures, rounded and spread lips",
      [N, merge({"open_jaw": 400}, lower_lip(-450)),
       merge({"open_jaw": 120}, upper_lip(100), lower_lip(40)),
       merge({"open_jaw": 250, "push_b_lip": 300, "push_t_lip": 300}, corners(-350, 0), lower_lip(-250)),
       merge({"open_jaw": 80}, corners(300, 100), lower_lip(-80)),
       merge({"open_jaw": 60}, lower_lip(250), {"push_b_lip": -200}),
       merge({"open_jaw": 500}, lower_lip(-560), upper_lip(-120)), N], 0.12)
