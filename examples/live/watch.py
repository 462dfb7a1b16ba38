#!/usr/bin/python3
"""Watches `sfae serve --render WxH`: asks for the rendered pictures and saves each one.

    python3 examples/live/watch.py OUT_DIR [--url ws://127.0.0.1:8642/] [--format jpeg|png]
                                   [--count N] [--token-file F]

Each picture arrives as one binary WebSocket message: a JSON line (the frame number and time on
the driving client's timeline, width, height, format) and then the image file's bytes. It is
saved as OUT_DIR/frame_NNNNN.jpg (or .png) under its frame number. Any client may watch while
another drives. Needs Debian's python3-websockets. The protocol: examples/docs/live-protocol.md.
"""
import argparse
import asyncio
import json
import os
import sys

import websockets


def split_picture(message):
    """(header dict, image bytes) of a picture message."""
    end = message.index(b"\n")
    return json.loads(message[:end].decode("utf-8")), message[end + 1:]


async def watch(url, out_dir, fmt="jpeg", count=0, token=None, on_picture=None):
    """Saves pictures until `count` arrived (0: until the server goes); returns their headers."""
    if token:
        url += ("&" if "?" in url else "?") + "token=" + token
    headers = []
    async with websockets.connect(url, max_size=1 << 26) as ws:
        hello = json.loads(await ws.recv())
        if not hello.get("pictures"):
            raise RuntimeError("this server renders no pictures: start it with --render WxH")
        await ws.send(json.dumps({"pictures": fmt}))
        try:
            async for message in ws:
                if isinstance(message, str):  # an error reply
                    print("sfae serve:", message, file=sys.stderr)
                    continue
                header, image = split_picture(message)
                ext = "jpg" if header["format"] == "jpeg" else "png"
                path = os.path.join(out_dir, "frame_%05d.%s" % (header["frame"], ext))
                with open(path + ".tmp", "wb") as f:
                    f.write(image)
                os.replace(path + ".tmp", path)
                headers.append(header)
                if on_picture:
                    on_picture(header, image)
                if count and len(headers) >= count:
                    break
        except websockets.ConnectionClosed:
            pass
    return headers


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out_dir")
    p.add_argument("--url", default="ws://127.0.0.1:8642/")
    p.add_argument("--format", choices=["jpeg", "png"], default="jpeg")
    p.add_argument("--count", type=int, default=0, help="stop after N pictures (0: never)")
    p.add_argument("--token-file")
    a = p.parse_args()
    os.makedirs(a.out_dir, exist_ok=True)
    token = open(a.token_file).read().strip() if a.token_file else None
    try:
        headers = asyncio.run(watch(a.url, a.out_dir, a.format, a.count, token))
    except KeyboardInterrupt:
        return 0
    except (OSError, RuntimeError, websockets.WebSocketException) as e:
        print("watch.py:", e, file=sys.stderr)
        return 1
    print("saved %d picture(s) to %s" % (len(headers), a.out_dir))
    return 0


if __name__ == "__main__":
    sys.exit(main())
