#!/usr/bin/python3
"""Plays a .fap file into `sfae serve`, in real time, one WebSocket message per frame.

    python3 examples/live/play_fap.py talk.fap [--url ws://127.0.0.1:8642/] [--token-file F]

Each frame goes as the two lines the file holds for it (mask line and value line), sent when it
is due at the file's rate, so the server applies it on time; the server's replies (errors only)
are printed. Needs Debian's python3-websockets. The protocol: examples/docs/live-protocol.md.
"""
import argparse
import asyncio
import sys
import time

import websockets


def fap_frames(path):
    """(fps, [(frame number, 'mask line\\nvalue line')]) of a .fap file (comments skipped)."""
    with open(path, encoding="utf-8-sig") as f:
        lines = [l.strip() for l in f]
    lines = [l for l in lines if l and not l.startswith("#")]
    fps = float(lines[0].split()[-2])
    frames = []
    for mask, values in zip(lines[1::2], lines[2::2]):
        frames.append((int(values.split()[0]), mask + "\n" + values + "\n"))
    return fps, frames


async def play(url, path, token=None):
    """Sends every frame of `path` when it is due; returns the server's replies."""
    fps, frames = fap_frames(path)
    if token:
        url += ("&" if "?" in url else "?") + "token=" + token
    replies = []
    async with websockets.connect(url, max_size=1 << 20) as ws:
        hello = await ws.recv()
        first = frames[0][0] if frames else 0
        start = time.monotonic()

        async def listen():
            async for reply in ws:
                replies.append(reply)
                print("sfae serve:", reply, file=sys.stderr)

        listener = asyncio.ensure_future(listen())
        for number, text in frames:
            delay = start + (number - first) / fps - time.monotonic()
            if delay > 0:
                await asyncio.sleep(delay)
            await ws.send(text)
        await asyncio.sleep(0.2)  # the last replies
        listener.cancel()
    return hello, replies


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("fap")
    p.add_argument("--url", default="ws://127.0.0.1:8642/")
    p.add_argument("--token-file")
    a = p.parse_args()
    token = open(a.token_file).read().strip() if a.token_file else None
    asyncio.run(play(a.url, a.fap, token))


if __name__ == "__main__":
    main()
