#!/usr/bin/env python3
"""Faces that read, judged by an expression recogniser nobody here wrote.

Renders front views with `sfae render` (the built-in face and, when given, a loaded head), runs
judge_expressions.js on them once, prints the table of what the recogniser reads, and checks what
SFAE already promises: every render has a detectable face, a loaded head that reads neutral at
rest still does and the built-in face at rest reads neutral too (its lids reach over the iris as a
face at rest does, data/face.json), joy, sadness, anger, fear and surprise read happy, sad,
angry, fearful and surprised on every head (and the issue's closed-lip strong smile happy on the
built-in face), and the recogniser's probability of the intended class rises with the
intensity, 21, 42, 63, on every head.

usage: expressions_read.py SFAE NODE JUDGE_JS OUT_DIR [MESH FP]
"""
import json
import os
import subprocess
import sys

SMILE = ["raise_l_cornerlip=500", "raise_r_cornerlip=500", "raise_l_cornerlip_o=500",
         "raise_r_cornerlip_o=500", "stretch_l_cornerlip=400", "stretch_r_cornerlip=400",
         "stretch_l_cornerlip_o=400", "stretch_r_cornerlip_o=400", "lift_l_cheek=400",
         "lift_r_cheek=400"]
EXPRESSIONS = ["joy", "sadness", "anger", "fear", "disgust", "surprise"]
# Expressions that read on a head at rest neutral, with the class the recogniser should give.
RISING = {"joy": "happy", "sadness": "sad", "anger": "angry", "fear": "fearful", "surprise": "surprised"}


def render(sfae, out, model, args):
    cmd = [sfae, "render", "--camera", "front", "--size", "640x640", "--out", out] + model + args
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"expressions_read: {' '.join(cmd)} failed:\n{r.stderr}")


def main():
    if len(sys.argv) not in (5, 7):
        sys.exit(__doc__)
    sfae, node, judge, out = sys.argv[1:5]
    os.makedirs(out, exist_ok=True)
    heads = [("built-in face", "builtin", [])]
    if len(sys.argv) == 7:
        heads.append(("ICT head", "ict", ["--model", sys.argv[5], "--fp", sys.argv[6]]))
    shots = {}  # (head key, label) -> png
    for _, key, model in heads:
        cases = [("neutral", []), ("strong smile", sum((["--set", s] for s in SMILE), []))]
        cases += [(e, ["--expression", f"{e},63"]) for e in EXPRESSIONS]
        # intensity 21 and 42 of the expressions that read, for the rise with intensity
        cases += [(f"{e} {i}", ["--expression", f"{e},{i}"]) for e in RISING for i in (21, 42)]
        for label, args in cases:
            png = os.path.join(out, f"{key}_{label.replace(' ', '_')}.png")
            render(sfae, png, model, args)
            shots[(key, label)] = png
    r = subprocess.run([node, judge] + list(shots.values()), capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"expressions_read: the judge failed:\n{r.stderr}")
    read = {}
    for line in r.stdout.splitlines():
        d = json.loads(line)
        read[d["file"]] = d
    labels = ["neutral"] + EXPRESSIONS + ["strong smile"]
    table = ["| head | " + " | ".join(labels) + " |", "|---" * (len(labels) + 1) + "|"]
    for name, key, _ in heads:
        cells = []
        for label in labels:
            d = read.get(shots.get((key, label)), None)
            cells.append("–" if d is None else (f"{d['best']} {d['p']:.2f}" if d["face"] else "no face"))
        table.append(f"| {name} | " + " | ".join(cells) + " |")
    text = "\n".join(table) + "\n"
    with open(os.path.join(out, "expressions_table.md"), "w") as f:
        f.write(text)
    print(text)

    failures = []
    for (key, label), png in shots.items():
        if not read[png]["face"]:
            failures.append(f"{key} {label}: no face found")
    def reads(key, label):
        return read[shots[(key, label)]]
    # The issue's own reference: a hand-made closed-lip smile reads happy on the built-in face.
    if reads("builtin", "strong smile").get("best") != "happy":
        failures.append(f"builtin: the strong smile does not read happy: {reads('builtin', 'strong smile')}")
    # The expressions that read (README "Does the face read?"): all but disgust, on every head.
    wanted = RISING
    for _, key, _ in heads:
        for label, cls in wanted.items():
            if reads(key, label).get("best") != cls:
                failures.append(f"{key}: {label} does not read {cls}: {reads(key, label)}")
    for _, key, _ in heads:
        d = reads(key, "neutral")
        if d.get("best") != "neutral" or d["p"] < 0.9:
            failures.append(f"{key}: the head at rest does not read neutral: {d}")
    for _, key, _ in heads:
        for e, cls in RISING.items():
            p = [reads(key, f"{e} {i}")["expressions"][cls] for i in (21, 42)]
            p.append(reads(key, e)["expressions"][cls])
            print(f"{key}: {e} at intensity 21, 42, 63: {cls} {p[0]:.2f}, {p[1]:.2f}, {p[2]:.2f}")
            if not (p[0] <= p[1] + 0.02 and p[1] <= p[2] + 0.02 and p[2] > p[0]):
                failures.append(f"{key}: {cls} does not rise with the intensity of {e}: {p}")
    if failures:
        sys.exit("expressions_read: " + "\n".join(failures))


if __name__ == "__main__":
    main()
