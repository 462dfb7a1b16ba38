#!/usr/bin/python3
"""Latency of `sfae serve` and `sfae view --serve` at 60 frames a second of input.

    tests/bench/bench_live.py SFAE [--seconds 5] [--json OUT]

For 2 and for 10 clients: one client drives, sending a frame every 1/60 s (examples/fap/talk.fap's
frames in turn, as JSON with their times); the others send the same stream at the same rate and
are refused (another client drives), which is the load of an audience that tries to drive. The
server measures from each frame's arrival (or due time) to the deformed face (`serve`) and to the
rendered picture (`view --serve`, and `serve --render 640x480` with every client watching JPEG
pictures, under the display in DISPLAY); its summary line gives the median and the 99th
percentile. With the renderer the driver also measures, on its own clock, from sending a frame
to receiving that frame's picture (the round trip a remote agent sees, decoded by nobody). Prints
one line per run and, with --json, the figures.
"""
import argparse
import asyncio
import json
import os
import re
import signal
import subprocess
import sys
import time

import websockets

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "examples", "live"))
import play_fap  # noqa: E402


def frames_as_json(path):
    """The file's frames as JSON messages without times (times are added when sent)."""
    _, frames = play_fap.fap_frames(path)
    out = []
    for _, text in frames:
        mask, values = text.split("\n")[:2]
        flags = mask.split()
        vals = values.split()[1:]
        faps, k = {}, 0
        for n, f in enumerate(flags, start=1):
            if f == "1" and n > 2:
                faps[str(n)] = float(vals[k])
                k += 1
        out.append(faps)
    return out


async def client(url, frames, seconds, fps, watch=False, round_trips=None):
    async with websockets.connect(url, max_size=1 << 24) as ws:
        await ws.recv()
        if watch:
            await ws.send(json.dumps({"pictures": "jpeg"}))
        sent = {}

        async def receive():
            # Replies (the refused clients get one per message) and pictures.
            async for m in ws:
                if isinstance(m, bytes) and round_trips is not None:
                    header = json.loads(m[:m.index(b"\n")])
                    if header["frame"] in sent:
                        round_trips.append((time.monotonic() - sent[header["frame"]]) * 1e3)

        receiver = asyncio.ensure_future(receive())
        start = time.monotonic()
        k = 0
        while time.monotonic() - start < seconds:
            due = start + k / fps
            delay = due - time.monotonic()
            if delay > 0:
                await asyncio.sleep(delay)
            sent[k] = time.monotonic()
            await ws.send(json.dumps({"t": k / fps, "faps": frames[k % len(frames)]}))
            k += 1
        await asyncio.sleep(0.3)  # the last pictures
        receiver.cancel()


def percentiles(v):
    v = sorted(v)
    return (v[len(v) // 2], v[min(len(v) - 1, int(0.99 * (len(v) - 1) + 0.5))]) if v else None


def run(sfae, mode, clients, seconds, fps=60):
    view, render = mode == "view", mode == "render"
    cmd = [sfae, "view", "--serve", "0", "--size", "1280x720"] if view else \
        [sfae, "serve", "--port", "0", "--fps", str(fps)] + (["--render", "640x480"] if render else [])
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = proc.stdout.readline()
    url = line.split("listening on ")[1].split()[0]
    frames = frames_as_json(os.path.join(ROOT, "examples", "fap", "talk.fap"))
    round_trips = []

    async def all_clients():
        # The driver connects first; the audience a moment later.
        driver = asyncio.ensure_future(client(url, frames, seconds, fps, render, round_trips))
        await asyncio.sleep(0.2)
        audience = [client(url, frames, seconds - 0.2, fps, render) for _ in range(clients - 1)]
        await asyncio.gather(driver, *audience)

    asyncio.run(all_clients())
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    summary = [l for l in out.splitlines() if "latency" in l][-1]
    def grab(key):
        m = re.search(key + r": median ([0-9.]+) ms, 99th percentile ([0-9.]+) ms", summary)
        return (float(m.group(1)), float(m.group(2))) if m else None
    applied = int(re.search(r"([0-9]+) frame\(s\) applied", summary).group(1))
    late = int(re.search(r"([0-9]+) late", summary).group(1))
    sent = re.search(r"([0-9]+) picture\(s\) sent, ([0-9]+) skipped", summary)
    return {"mode": mode, "clients": clients, "applied": applied,
            "late": late, "deformed": grab("deformed face"),
            "rendered": grab("rendered picture"),
            "pictures_sent": int(sent.group(1)) if sent else 0,
            "pictures_skipped": int(sent.group(2)) if sent else 0,
            "round_trip": percentiles(round_trips)}


def main():
    p = argparse.ArgumentParser()
    p.add_argument("sfae")
    p.add_argument("--seconds", type=float, default=5)
    p.add_argument("--json")
    a = p.parse_args()
    results = []
    for mode in ("serve", "view", "render"):
        if mode != "serve" and not os.environ.get("DISPLAY"):
            continue
        for clients in (2, 10):
            r = run(a.sfae, mode, clients, a.seconds)
            results.append(r)
            print(r, flush=True)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(results, f, indent=1)


if __name__ == "__main__":
    main()
