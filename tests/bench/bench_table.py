#!/usr/bin/env python3
"""Builds SFAE's performance table from one benchmark run (scripts/bench.sh writes the inputs).

Reads, from the run directory: deform.json, frame.json, scale.json (Google Benchmark JSON with
median aggregates), interactive.json and batch.json (the two drivers' own summaries). Prints one
markdown table (figure, SFAE, baseline, ratio, goal, met?) and the machine line; with --readme
FILE, also puts them into FILE's "## Performance" section (created at the end if missing).
"""
import json
import math
import os
import sys

UNIT = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def load(run_dir, name):
    path = os.path.join(run_dir, name)
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"bench_table: {path}: {e}")


def medians(doc, clock="real_time"):
    """name -> (seconds, counters) of every benchmark's median aggregate (or its only run).

    One-thread figures read cpu_time (the benchmark thread's own time: on a shared machine the
    wall clock also counts what other processes take); two-thread figures must read real_time.
    """
    out = {}
    for b in doc.get("benchmarks", []):
        name = b.get("run_name", b["name"])
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        secs = b[clock] * UNIT[b.get("time_unit", "ns")]
        if b.get("run_type") == "aggregate" or name not in out:
            out[name] = (secs, b)
    return out


def fmt_time(s):
    if s < 1e-3:
        return f"{s * 1e6:.1f} µs"
    if s < 1:
        return f"{s * 1e3:.2f} ms"
    return f"{s:.2f} s"


def yes(ok):
    return "yes" if ok else "**no**"


def main(argv):
    if len(argv) < 2:
        sys.exit("usage: bench_table.py RUN_DIR [--readme README.md]")
    run_dir = argv[1]
    readme = argv[argv.index("--readme") + 1] if "--readme" in argv else None

    deform = load(run_dir, "deform.json")
    d = medians(deform, "cpu_time")
    f = medians(load(run_dir, "frame.json"), "cpu_time")
    sc = medians(load(run_dir, "scale.json"))
    stages = {k: v for k, v in sc.items() if k.startswith("Scale/Stages")}
    sc = {k: v for k, v in sc.items() if not k.startswith("Scale/Stages")}
    inter = load(run_dir, "interactive.json")
    batch = load(run_dir, "batch.json")

    rows = []
    sfae, counters = d["Deform/SFAE"]
    direct, floor = d["Deform/Direct"][0], d["Deform/Floor"][0]
    tris = int(counters["triangles"])
    pts = int(counters["points"])
    infl = int(counters["influenced"])
    rows.append((f"Deformation, built-in face ({tris:,} triangles, {pts:,} points, {infl:,} "
                 "influenced), 66 FAPs, 1 thread: vs direct (A)",
                 fmt_time(sfae), fmt_time(direct),
                 f"{direct / sfae:.0f}× faster" if direct >= sfae else
                 f"{sfae / direct:.2f}× slower",
                 "≥ 20× faster", yes(direct / sfae >= 20)))
    rows.append(("Deformation: vs memory floor (B, memcpy of the bytes moved)", fmt_time(sfae),
                 fmt_time(floor), f"{sfae / floor:.1f}× the floor", "within 3×",
                 yes(sfae / floor <= 3)))
    frame = f["Frame/SFAE"][0]
    rows.append(("Full frame (deformation, auxiliary, furrows, normals, wrinkles, head pose), "
                 "1 thread", fmt_time(frame), "–", "–", "≤ 1 ms", yes(frame <= 1e-3)))
    # Real streams: the fold corpus's frames one after the other, against the stress frame.
    if "Deform/Streams" in d and "Frame/Streams" in f:
        ds, dsc = d["Deform/Streams"]
        fs = f["Frame/Streams"][0]
        n = int(dsc.get("frames", 0))
        rows.append((f"Deformation, frames of real streams (the fold corpus: {n} frames of jaw "
                     "with lips, smiles, blinks, brows, head and eyes, speech, cycled), 1 thread",
                     fmt_time(ds), fmt_time(sfae) + " (the 66-FAP stress frame)",
                     f"{sfae / ds:.1f}× less", "≤ 1 ms", yes(ds <= 1e-3)))
        rows.append(("Full frame on the same frames of real streams, 1 thread", fmt_time(fs),
                     fmt_time(frame) + " (the stress frame)", f"{frame / fs:.1f}× less",
                     "≤ 1 ms", yes(fs <= 1e-3)))
    ns, nv = f["Normals/SFAE"][0], f["Normals/VTK"][0]
    nvd = f.get("Normals/VTKDefaults", (None,))[0]
    extra = f" (defaults: {fmt_time(nvd)})" if nvd else ""
    rows.append(("Normals: vtkSFAEPointNormals vs vtkPolyDataNormals (same output settings), "
                 "1 thread", fmt_time(ns), fmt_time(nv) + extra, f"{nv / ns:.0f}× faster",
                 "≥ 10× faster", yes(nv / ns >= 10)))

    # Scale: the rows of each size, 2 threads against 1.
    sizes = sorted({int(v[1]["triangles"]) for v in sc.values()})
    by = {}
    for name, (secs, b) in sc.items():
        by[(int(b["triangles"]), int(b["threads"]))] = (secs, b)
    per_point = {}
    for t in sizes:
        one, two = by.get((t, 1)), by.get((t, 2))
        if not one or not two:
            continue
        infl = one[1]["influenced"]
        per_point[t] = two[0] / infl
    smallest = min((t for t in per_point if t >= 50_000), default=None)
    for t in sizes:
        one, two = by.get((t, 1)), by.get((t, 2))
        if not one or not two:
            continue
        infl = int(one[1]["influenced"])
        label = (f"Scale: {t / 1e3:,.0f}k triangles ({int(one[1]['points']):,} points, "
                 f"{infl:,} influenced), full frame, 2 threads vs 1; "
                 f"{two[0] / infl * 1e9:.0f} ns per influenced point")
        if t == max(sizes):
            goal, ok = "≤ 20 ms on 2 threads; linear", two[0] <= 20e-3
            if smallest:
                ok = ok and per_point[t] <= 1.5 * per_point[smallest]
        elif t >= 50_000 and smallest:
            goal, ok = "linear (≤ 1.5× the 60k cost per point)", \
                per_point[t] <= 1.5 * per_point[smallest]
        else:
            goal, ok = "(reference)", None
        cpu2 = two[1]["cpu_time"] * UNIT[two[1].get("time_unit", "ns")]
        label += f"; CPU of all threads per frame: {fmt_time(cpu2)}"
        rows.append((label, fmt_time(two[0]), fmt_time(one[0]) + " (1 thread)",
                     f"{one[0] / two[0]:.2f}× speed-up", goal, "–" if ok is None else yes(ok)))

    # Where the largest frame goes on two threads, against what streaming its arrays costs.
    for name, (secs, b) in stages.items():
        parts = ", ".join(f"{k[:-3]} {b[k]:.1f}" for k in
                          ("deform_ms", "auxiliary_ms", "furrow_ms", "normals_ms", "wrinkle_ms",
                           "headpose_ms") if k in b)
        floor_ms = b.get("stream_floor_ms", 0)
        rows.append((f"Scale: the largest frame on 2 threads by stage, ms ({parts}); it writes "
                     f"{b.get('written_MB', 0):.0f} MB of arrays, memcpy streams "
                     f"{b.get('copy_GBps', 0):.1f} GB/s on 2 threads: reading and writing that "
                     "once is the floor",
                     fmt_time(secs), f"{floor_ms:.2f} ms (floor)",
                     f"{secs * 1e3 / floor_ms:.1f}× the floor" if floor_ms else "–",
                     "(what limits the 1M row)", "–"))

    cores = os.cpu_count() or 1
    # One row per shading mode, both from the same interleaved run; Gouraud (the default) has
    # the unsuffixed keys and the empty-window figure (which does not depend on the shading).
    for sfx, mode in (("", "Gouraud"), ("_phong", "Phong")):
        if "fps_median" + sfx not in inter:
            continue
        fps = inter["fps_median" + sfx]
        icpu = inter.get("cpu_ms_per_frame" + sfx, 0)
        label = (f"Interactive: slider drag in the viewer, {mode} shading, 1280×720, Xvfb, "
                 f"MSAA off ({inter['renders_per_move' + sfx]:.1f} renders per move")
        if icpu:
            label += (f", {icpu:.0f} ms CPU per frame: {cores} idle cores would give at most "
                      f"{1e3 * cores / icpu:.0f} fps")
        empty = inter.get("empty_window_fps_median")
        if empty and not sfx:
            label += f"; the same window with nothing in it: {empty:.0f} fps"
        face_only = inter.get("face_only_fps_median" + sfx)
        if face_only:
            label += f"; with the face alone: {face_only:.0f} fps"
        rows.append((label + ")", f"{fps:.1f} fps", "–", "–", "≥ 60 fps", yes(fps >= 60)))
    bfps = batch["fps_median"]
    bcpu = batch.get("cpu_ms_per_frame", 0)
    rows.append((f"Batch: `sfae render` of {batch['frames']} frames at 1280×720 (PNG), Gouraud "
                 f"shading, FXAA on, peak memory {batch['peak_rss_mb']:.0f} MB, {bcpu:.0f} ms CPU "
                 "per frame",
                 f"{bfps:.1f} fps ({batch['seconds_median']:.2f} s)", "real time: 25 fps",
                 f"{bfps / 25:.2f}× real time", "> 25 fps", yes(bfps > 25)))
    nfps = batch.get("fps_median_no_aa")
    if nfps:
        ncpu = batch.get("cpu_ms_per_frame_no_aa", 0)
        rows.append((f"Batch with `--antialias off` (no FXAA), Gouraud shading, same file, "
                     f"{ncpu:.0f} ms CPU per frame",
                     f"{nfps:.1f} fps", "real time: 25 fps", f"{nfps / 25:.2f}× real time",
                     "> 25 fps", yes(nfps > 25)))

    # Speech: a minute of lips and non-verbal layer, and eSpeak NG's synthesis, against real time.
    speech_file = os.path.join(run_dir, "speech.json")
    if os.path.exists(speech_file):
        sp = medians(load(run_dir, "speech.json"), "cpu_time")
        if "Speech/LipSync" in sp:
            secs, c = sp["Speech/LipSync"]
            dur = c.get("speech_seconds", 60)
            rows.append((f"Speech: `sfae speak`'s lips and non-verbal layer for {dur:.0f} s of "
                         f"speech ({int(c.get('frames', 0)):,} frames at 25 fps), 1 thread",
                         fmt_time(secs), f"real time: {dur:.0f} s",
                         f"{dur / secs:,.0f}× real time", "≥ 100× real time",
                         yes(dur / secs >= 100)))
        if "Speech/Espeak" in sp:
            secs, c = sp["Speech/Espeak"]
            dur = c.get("speech_seconds", 1)
            rows.append((f"Speech: eSpeak NG's synthesis of a {dur:.1f} s sentence (audio and "
                         "phoneme events), 1 thread", fmt_time(secs), f"real time: {dur:.1f} s",
                         f"{dur / secs:.0f}× real time", "faster than real time",
                         yes(dur / secs > 1)))

    # Live: latency at 60 fps of input (tests/bench/bench_live.py), one row per mode and client count.
    live_file = os.path.join(run_dir, "live.json")
    if os.path.exists(live_file):
        with open(live_file) as fh:
            live = json.load(fh)
        frame_ms = 1e3 / 60
        for r in live:
            n, late = r["clients"], r["late"]
            if r["mode"] == "serve":
                med, p99 = r["deformed"]
                rows.append((f"Live: `sfae serve`, 60 fps of input, {n} clients (one drives, "
                             f"{late} late of {r['applied']}): arrival to the deformed face, "
                             "median (99th percentile)", f"{med:.2f} ms ({p99:.2f} ms)",
                             f"a frame: {frame_ms:.1f} ms", f"{frame_ms / p99:.0f}× inside",
                             "99th percentile within a frame", yes(p99 < frame_ms)))
            elif r["mode"] == "view" and r.get("rendered"):
                med, p99 = r["rendered"]
                rows.append((f"Live: `sfae view --serve`, 1280×720 under Xvfb, {n} clients: "
                             "arrival to the rendered picture, median (99th percentile)",
                             f"{med:.1f} ms ({p99:.1f} ms)", f"a frame: {frame_ms:.1f} ms",
                             f"{med / frame_ms:.1f} frames", "median within 2 frames",
                             yes(med < 2 * frame_ms)))
            elif r["mode"] == "render" and r.get("rendered"):
                med, p99 = r["rendered"]
                label = (f"Live: `sfae serve --render 640x480`, {n} clients all watching JPEG "
                         f"({r['pictures_sent']:,} pictures sent, {r['pictures_skipped']} skipped): "
                         "arrival to the encoded picture, median (99th percentile)")
                if r.get("round_trip"):
                    rt = r["round_trip"]
                    label += (f"; the driver's round trip, frame sent to its picture received: "
                              f"{rt[0]:.1f} ms ({rt[1]:.1f} ms)")
                rows.append((label, f"{med:.1f} ms ({p99:.1f} ms)", f"a frame: {frame_ms:.1f} ms",
                             f"{med / frame_ms:.1f} frames", "median within 2 frames",
                             yes(med < 2 * frame_ms)))

    ctx = deform.get("context", {})
    machine = ctx.get("machine", inter.get("machine", "unknown machine"))
    mhz = ctx.get("mhz_per_cpu")
    lines = ["| figure | SFAE | baseline | ratio | goal | met? |", "|---|---|---|---|---|---|"]
    for r in rows:
        lines.append("| " + " | ".join(str(c) for c in r) + " |")
    lines.append("")
    load_avg = ""
    try:
        with open(os.path.join(run_dir, "loadavg.txt")) as fh:
            load_avg = fh.read().split()[0]
    except OSError:
        pass
    lines.append(f"Machine: {machine}" + (f", {mhz} MHz" if mhz else "") +
                 (f", load average {load_avg} when the run started" if load_avg else "") +
                 f"; {ctx.get('date', '')}. Medians of interleaved repetitions after warm-up "
                 "(scripts/bench.sh); one-thread rows are the thread's CPU time, two-thread rows, "
                 "frame rates and the batch are wall-clock.")
    table = "\n".join(lines)
    print(table)

    if readme:
        with open(readme) as fh:
            text = fh.read()
        marker = "## Performance"
        start = text.find("\n" + marker + "\n")
        body = open(os.path.join(os.path.dirname(__file__), "README_section.md")).read()
        section = marker + "\n\n" + body.replace("@TABLE@", table).strip() + "\n"
        if start < 0:
            text = text.rstrip("\n") + "\n\n" + section
        else:
            end = text.find("\n## ", start + 1)
            text = text[:start + 1] + section + (text[end:] if end >= 0 else "")
        with open(readme, "w") as fh:
            fh.write(text)


if __name__ == "__main__":
    main(sys.argv)
