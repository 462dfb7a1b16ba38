#!/usr/bin/python3
"""Latency of `sfae serve` and `sfae view --serve` at 60 frames a second of input.

    tests/bench/bench_live.py SFAE [--seconds 5] [--json OUT]

For 2 and for 10 clients: one client drives, sending a frame every 1/60 s (examples/fap/talk.fap's
frames in turn, as JSON with their times); the others send the same stream at the same rate and
are refused (another client drives), which is the load of an audience that tries to drive. The
server measures from each frame's arrival (or due time) to the deformed face (`serve`) and to the
rendered picture (`view --serve`, under the display in DISPLAY); its summary line gives the
median and the 99th percentile. Prints one line per run and, with --json, the figures.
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


async def client(url, frames, seconds, fps):
    async with websockets.connect(url) as ws:
        await ws.recv()
        start = time.monotonic()
        k = 0
        while time.monotonic() - start < seconds:
            due = start + k / fps
            delay = due - time.monotonic()
            if delay > 0:
                await asyncio.sleep(delay)
            await ws.send(json.dumps({"t": k / fps, "faps": frames[k % len(frames)]}))
            k += 1
            # Drain replies (the refused clients get one per message).
            try:
                while True:
                    await asyncio.wait_for(ws.recv(), 0.0001)
            except (asyncio.TimeoutError, websockets.ConnectionClosed):
                pass


def run(sfae, view, clients, seconds, fps=60):
    cmd = [sfae, "view", "--serve", "0", "--size", "1280x720"] if view else \
        [sfae, "serve", "--port", "0", "--fps", str(fps)]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = proc.stdout.readline()
    url = line.split("listening on ")[1].split()[0]
    frames = frames_as_json(os.path.join(ROOT, "examples", "fap", "talk.fap"))

    async def all_clients():
        # The driver connects first; the audience a moment later.
        driver = asyncio.ensure_future(client(url, frames, seconds, fps))
        await asyncio.sleep(0.2)
        audience = [client(url, frames, seconds - 0.2, fps) for _ in range(clients - 1)]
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
    return {"mode": "view" if view else "serve", "clients": clients, "applied": applied,
            "late": late, "deformed": grab("deformed face"),
            "rendered": grab("rendered picture")}


def main():
    p = argparse.ArgumentParser()
    p.add_argument("sfae")
    p.add_argument("--seconds", type=float, default=5)
    p.add_argument("--json")
    a = p.parse_args()
    results = []
    for view in (False, True):
        if view and not os.environ.get("DISPLAY"):
            continue
        for clients in (2, 10):
            r = run(a.sfae, view, clients, a.seconds)
            results.append(r)
            print(r, flush=True)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(results, f, indent=1)


if __name__ == "__main__":
    main()
