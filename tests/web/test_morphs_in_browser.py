#!/usr/bin/python3
"""A real consumer of SFAE's glTF: three.js (npm) in Debian's headless Chromium.

Exports the built-in face with ARKit morph targets (and an animated one), opens them with
examples/web/morphs.html, sets shapes to 1 and takes screenshots. A shape must change the
picture where its own morph target moves the face (the page projects the target's moved vertices
to the screen) and nowhere else; mouthSmileLeft must change the face's own left, which is the
picture's right. One frame of the animation must show the shapes the exporter fitted to it.

Usage: test_morphs_in_browser.py SFAE SOURCE_DIR WORK_DIR. Exit 77 (skipped) without three.js
or chromium, which scripts/setup.sh installs.
"""
import functools
import http.server
import json
import os
import shutil
import subprocess
import sys
import tempfile
import threading

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

SIZE = (640, 640)
# A pixel has changed when a channel differs by more than this (of 255): beyond the noise of
# SwiftShader's rasterisation of the same scene twice.
CHANGED = 12


def read_png(path):
    r = vtk.vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    a = vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, -1)[::-1, :, :3]
    return a.astype(np.int16)


class QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def serve(directory):
    handler = functools.partial(QuietHandler, directory=directory)
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


class Browser:
    def __init__(self, chromium, base, work):
        self.chromium, self.base, self.work = chromium, base, work

    def run(self, url, action, text=False):
        args = [self.chromium, "--headless=new", "--no-sandbox", "--disable-gpu-sandbox",
                "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--hide-scrollbars",
                "--user-data-dir=" + os.path.join(self.work, "profile"),
                "--window-size=%d,%d" % SIZE, "--virtual-time-budget=20000", action, url]
        # The browser is not ours to sanitize: the sanitizer build's preloads stay with sfae.
        env = {k: v for k, v in os.environ.items() if k not in ("LD_PRELOAD", "ASAN_OPTIONS",
                                                                  "LSAN_OPTIONS", "UBSAN_OPTIONS")}
        return subprocess.run(args, check=True, capture_output=True, text=text, timeout=180,
                              env=env)

    def url(self, glb, query):
        return "%s/morphs.html?glb=%s&ui=0&size=%dx%d&%s" % (self.base, glb, SIZE[0], SIZE[1], query)

    def shot(self, name, glb, query=""):
        out = os.path.join(self.work, name + ".png")
        self.run(self.url(glb, query), "--screenshot=" + out)
        return read_png(out)

    def report(self, glb, query):
        dom = self.run(self.url(glb, query + "&report=1"), "--dump-dom", text=True).stdout
        start = dom.find('<pre id="report">')
        if start < 0:
            raise SystemExit("the page wrote no report: " + dom[:400])
        text = dom[start + len('<pre id="report">'):dom.find("</pre>", start)]
        return json.loads(text.replace("&quot;", '"').replace("&amp;", "&"))


def changed(a, b):
    return np.abs(a - b).max(axis=2) > CHANGED


def check_shape(browser, glb, neutral, name, failures, expect_side=None):
    img = browser.shot(name, glb, "set=%s:1" % name)
    box = browser.report(glb, "set=%s:1" % name)["boxes"][name]
    diff = changed(neutral, img)
    ys, xs = np.nonzero(diff)
    if len(xs) < 50:
        failures.append("%s: the picture hardly changes (%d pixels)" % (name, len(xs)))
        return
    # The target's own extent on the screen, with a margin for shading that spreads a little
    # beyond the moved vertices (normals change around them).
    x0, y0, x1, y1 = box
    margin = 0.04 * SIZE[0]
    inside = (xs >= x0 - margin) & (xs <= x1 + margin) & (ys >= y0 - margin) & (ys <= y1 + margin)
    outside = int((~inside).sum())
    print("%s: %d pixels changed, %d outside the target's box [%.0f %.0f %.0f %.0f]"
          % (name, len(xs), outside, x0, y0, x1, y1))
    if outside > 0.01 * len(xs):
        failures.append("%s: %d of %d changed pixels lie outside where its target moves the face"
                        % (name, outside, len(xs)))
    if expect_side == "picture-right" and np.median(xs) <= SIZE[0] / 2:
        failures.append("%s: changes the picture's left (the face's right); ARKit's Left is the "
                        "face's own left" % name)


def main():
    sfae, source, work = sys.argv[1:4]
    three = os.path.join(source, ".tools", "three", "node_modules")
    chromium = shutil.which("chromium")
    if not os.path.isdir(os.path.join(three, "three")) or not chromium:
        print("skipped: needs chromium and three.js (scripts/setup.sh installs both)")
        return 77
    os.makedirs(work, exist_ok=True)
    site = tempfile.mkdtemp(dir=work)
    shutil.copy(os.path.join(source, "examples", "web", "morphs.html"), site)
    os.symlink(three, os.path.join(site, "node_modules"))
    subprocess.run([sfae, "export", "--gltf", os.path.join(site, "face.glb"), "--morphs", "arkit"],
                   check=True)
    # An animation: frame 0 neutral, frame 1 a left smile and a right blink, as FAP values (the
    # shapes' own, from data/arkit.json; FAP numbers from the names' order in
    # data/common.schema.json, which the schema test holds to the C++ tables).
    names = json.load(open(os.path.join(source, "data", "common.schema.json")))["$defs"]["fapName"]["enum"]
    arkit = {s["name"]: s["faps"] for s in
             json.load(open(os.path.join(source, "data", "arkit.json")))["shapes"]}
    values = {}
    for shape in ("mouthSmileLeft", "eyeBlinkRight"):
        for name, v in arkit[shape].items():
            if not name.startswith("_"):
                values[names.index(name) + 1] = values.get(names.index(name) + 1, 0) + v
    fap = os.path.join(site, "smile_blink.fap")
    with open(fap, "w") as f:
        f.write("2.1 smile_blink 25 2\n")
        mask = ["0"] * 68
        for n in values:
            mask[n - 1] = "1"
        f.write(" ".join(mask) + "\n0 " + " ".join("0" for _ in values) + "\n")
        f.write(" ".join(mask) + "\n1 " + " ".join("%g" % values[n] for n in sorted(values)) + "\n")
    subprocess.run([sfae, "export", "--gltf", os.path.join(site, "anim.glb"), "--morphs", "arkit",
                    "--fap", fap], check=True)
    server = serve(site)
    browser = Browser(chromium, "http://127.0.0.1:%d" % server.server_address[1],
                      os.path.join(work, "shots"))
    os.makedirs(browser.work, exist_ok=True)
    failures = []
    neutral = browser.shot("neutral", "face.glb")
    again = browser.shot("neutral_again", "face.glb")
    noise = int(changed(neutral, again).sum())
    print("neutral twice: %d pixels differ" % noise)
    if noise:
        failures.append("the same scene renders differently twice (%d pixels)" % noise)
    check_shape(browser, "face.glb", neutral, "mouthSmileLeft", failures, "picture-right")
    for name in ("eyeBlinkLeft", "jawOpen", "browInnerUp", "cheekPuff"):
        check_shape(browser, "face.glb", neutral, name, failures)
    # The animation's second frame is the left smile with the right eye shut: the picture must
    # match the same shapes set by hand at the weights the exporter fitted.
    weights = browser.report("anim.glb", "time=0.06")["weights"]
    shown = {k: v for k, v in weights.items() if v > 1e-4}
    print("animation frame 1 weights:", json.dumps(shown, sort_keys=True))
    for name in ("mouthSmileLeft", "eyeBlinkRight"):
        if shown.get(name, 0) < 0.9:
            failures.append("animation frame 1: %s at %.2f, expected about 1"
                            % (name, shown.get(name, 0)))
    frame = browser.shot("anim_frame1", "anim.glb", "time=0.06")
    byhand = browser.shot("anim_byhand", "face.glb",
                          "set=" + ",".join("%s:%.4f" % kv for kv in shown.items()))
    mismatch = int(changed(frame, byhand).sum())
    print("animation frame vs the same weights set by hand: %d pixels differ" % mismatch)
    if mismatch > 0.001 * SIZE[0] * SIZE[1]:
        failures.append("animation frame 1 differs from its weights set by hand in %d pixels"
                        % mismatch)
    start = browser.shot("anim_frame0", "anim.glb", "time=0")
    if int(changed(start, neutral).sum()) > 0.001 * SIZE[0] * SIZE[1]:
        failures.append("animation frame 0 (all FAPs 0) is not the neutral face")
    server.shutdown()
    shutil.rmtree(site, ignore_errors=True)
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
