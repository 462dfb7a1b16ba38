"""sfae serve end to end (ctest live.serve): a .fap file played through a running server by the
example client comes back as the same file from --record; garbage, huge and truncated messages
get their replies (or, over the size limit, the WebSocket's close code 1009) and the server goes
on serving; a remote bind without a token is refused, and a wrong token gets no WebSocket; the
headless renderer (--render) sends every frame's picture to the clients watching, the same pixels
as `sfae render` draws for that frame."""
import asyncio
import json
import os
import pathlib
import signal
import subprocess
import sys
import tempfile
import unittest

import websockets

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples" / "live"))
import play_fap  # noqa: E402
import watch  # noqa: E402

SFAE = os.environ.get("SFAE_EXE", str(ROOT / "build" / "bin" / "sfae"))


class Server:
    """`sfae serve --port 0` on loopback (or `sfae view --serve 0` when `view`); its URL from the
    line it prints."""

    def __init__(self, *args, view=False):
        command = [SFAE, "view", "--serve", "0", *args] if view else \
            [SFAE, "serve", "--port", "0", *args]
        self.proc = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                     text=True)
        line = self.proc.stdout.readline()
        if "listening on" not in line:
            self.proc.kill()
            raise RuntimeError("sfae serve did not start: " + line + self.proc.stderr.read())
        self.url = line.split("listening on ")[1].split()[0]

    def stop(self):
        self.proc.send_signal(signal.SIGINT)
        out, err = self.proc.communicate(timeout=30)
        return self.proc.returncode, out, err


def frames_of(path):
    _, frames = play_fap.fap_frames(path)
    return [(n, [float(v) for v in t.split("\n")[1].split()[1:]], t.split("\n")[0].split())
            for n, t in frames]


class Serve(unittest.TestCase):
    def test_a_played_file_records_as_itself(self):
        with tempfile.TemporaryDirectory() as d:
            rec = os.path.join(d, "rec.fap")
            server = Server("--record", rec)
            original = str(ROOT / "examples" / "fap" / "smile.fap")
            _, replies = asyncio.run(play_fap.play(server.url, original))
            status, out, err = server.stop()
            self.assertEqual(replies, [], "no frame refused")
            self.assertEqual(status, 130, err)  # stopped by SIGINT, as render runs are
            self.assertIn("0 late", out)
            self.assertEqual(frames_of(rec), frames_of(original))

    @unittest.skipUnless(os.environ.get("DISPLAY"), "the viewer needs X (ctest runs this under Xvfb)")
    def test_the_viewer_shows_and_records_a_played_file(self):
        with tempfile.TemporaryDirectory() as d:
            rec = os.path.join(d, "rec.fap")
            server = Server("--record", rec, "--size", "640x480", view=True)
            original = str(ROOT / "examples" / "fap" / "talk.fap")
            _, replies = asyncio.run(play_fap.play(server.url, original))
            status, out, err = server.stop()
            self.assertEqual(replies, [])
            self.assertEqual(status, 0, err)  # SIGINT ends the window like its quit key
            self.assertIn("0 late", out)
            self.assertEqual(frames_of(rec), frames_of(original))

    def test_garbage_huge_and_truncated_messages(self):
        server = Server()

        async def abuse():
            async with websockets.connect(server.url, max_size=1 << 22) as ws:
                await ws.recv()
                replies = []
                for bad in ["hello", "{", "{\"faps\": {\"open_jaw\": \"wide\"}}", "\x00\xff",
                            "0 0 1\n", "{\"say\": \"\"}", "1" * 5000]:
                    await ws.send(bad)
                    replies.append(await ws.recv())
                await ws.send("x" * 200000)  # over the 64 KiB limit
                try:
                    await ws.recv()
                    closed = None
                except websockets.ConnectionClosed as e:
                    closed = e.code
            # The server still serves: a fresh client's good frame gets no reply.
            async with websockets.connect(server.url) as ws:
                await ws.recv()
                await ws.send("{\"faps\": {\"open_jaw\": 100}}")
                await ws.send("{\"bogus\": 1}")
                after = await ws.recv()
            return replies, closed, after

        replies, closed, after = asyncio.run(abuse())
        status, out, err = server.stop()
        self.assertEqual(len(replies), 7)
        for r in replies:
            self.assertIn("\"error\"", r)
        self.assertIn("found 'hello'", replies[0])
        self.assertIn("faps.open_jaw", replies[2])
        self.assertEqual(closed, 1009)
        self.assertIn("'bogus'", after)
        self.assertIn("\"message\": 2", after)
        self.assertEqual(status, 130, err)

    @unittest.skipUnless(os.environ.get("DISPLAY"), "the renderer needs X (ctest runs this under Xvfb)")
    def test_the_headless_renderer_sends_each_frame_to_its_watchers(self):
        import vtk
        from vtk.util.numpy_support import vtk_to_numpy

        def pixels(reader_class, data):
            """(width, height), RGB rows of an image file's bytes, decoded by VTK as a client would."""
            with tempfile.NamedTemporaryFile() as f:
                f.write(data)
                f.flush()
                r = reader_class()
                r.SetFileName(f.name)
                r.Update()
            img = r.GetOutput()
            return img.GetDimensions()[:2], vtk_to_numpy(img.GetPointData().GetScalars()).astype(int)

        original = str(ROOT / "examples" / "fap" / "smile.fap")
        with tempfile.TemporaryDirectory() as d:
            server = Server("--render", "320x240")
            png_dir, jpeg_dir = os.path.join(d, "png"), os.path.join(d, "jpeg")
            os.makedirs(png_dir)
            os.makedirs(jpeg_dir)
            got = {}

            async def session():
                # Both watch until the server goes (count 0), having asked before the first frame.
                watchers = [asyncio.ensure_future(watch.watch(server.url, png_dir, "png", 0,
                                                              on_picture=lambda h, i: got.setdefault(("png", h["frame"]), (h, i)))),
                            asyncio.ensure_future(watch.watch(server.url, jpeg_dir, "jpeg", 0,
                                                              on_picture=lambda h, i: got.setdefault(("jpeg", h["frame"]), (h, i))))]
                await asyncio.sleep(1.0)
                _, replies = await play_fap.play(server.url, original)
                await asyncio.sleep(1.0)  # the last pictures
                server.proc.send_signal(signal.SIGINT)
                return replies, await asyncio.wait_for(asyncio.gather(*watchers), 60)

            replies, (png_headers, jpeg_headers) = asyncio.run(session())
            out, err = server.proc.communicate(timeout=60)
            self.assertEqual(replies, [])
            self.assertEqual(server.proc.returncode, 130, err)
            self.assertIn("0 late", out)
            self.assertIn("%d picture(s) sent" % (len(png_headers) + len(jpeg_headers)), out)
            # A picture after every look that moved the face, showing the newest frame: each
            # frame's own where the renderer keeps up, the newest of several where it does not;
            # numbered and timed as the driver sent them, the last one last.
            numbers = [n for n, _, _ in frames_of(original)]
            for headers in (png_headers, jpeg_headers):
                got_numbers = [h["frame"] for h in headers]
                self.assertEqual(got_numbers, sorted(set(got_numbers)))
                self.assertTrue(set(got_numbers) <= set(numbers), got_numbers)
                self.assertEqual(got_numbers[-1], numbers[-1])
                # Sanitized, a picture takes several frames' time; unsanitized most frames get their
                # own even with other tests sharing the cores.
                least = len(numbers) // (4 if os.environ.get("SFAE_SANITIZED") else 2)
                self.assertGreaterEqual(len(got_numbers), least, got_numbers)
                for h in headers:
                    self.assertAlmostEqual(h["t"], h["frame"] / 25.0, places=6)
                    self.assertEqual((h["width"], h["height"]), (320, 240))
            # The picture nearest frame 30 is what `sfae render` draws for its frame, pixel for
            # pixel.
            shown = min((n for (fmt, n) in got if fmt == "png"), key=lambda n: abs(n - 30))
            batch = os.path.join(d, "batch")
            r = subprocess.run([SFAE, "render", "--fap", original, "--frames", str(shown), "--size",
                                "320x240", "--out", batch], capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            rendered = pathlib.Path(batch, "frame_%05d.png" % shown).read_bytes()
            size, want = pixels(vtk.vtkPNGReader, rendered)
            size_png, streamed = pixels(vtk.vtkPNGReader, got[("png", shown)][1])
            self.assertEqual(size_png, (320, 240))
            self.assertEqual(abs(want - streamed).max(), 0)
            first = min(n for (fmt, n) in got if fmt == "png")
            _, neutral = pixels(vtk.vtkPNGReader, got[("png", first)][1])
            self.assertGreater((abs(neutral - streamed).sum(axis=1) > 30).sum(), 500, "the smile shows")
            size_jpeg, jpeg = pixels(vtk.vtkJPEGReader, got[("jpeg", shown)][1])
            self.assertEqual(size_jpeg, (320, 240))
            self.assertLess(abs(want - jpeg).mean(), 3.0)
            self.assertTrue(pathlib.Path(png_dir, "frame_%05d.png" % shown).is_file())

    def test_a_server_without_the_renderer_refuses_pictures(self):
        server = Server()

        async def ask():
            async with websockets.connect(server.url) as ws:
                hello = await ws.recv()
                await ws.send("{\"pictures\": \"png\"}")
                reply = await ws.recv()
                await ws.send("{\"pictures\": \"gif\"}")
                return hello, reply, await ws.recv()

        hello, reply, bad = asyncio.run(ask())
        server.stop()
        self.assertIn("\"pictures\": null", hello)
        self.assertIn("--render", reply)
        self.assertIn("pictures", json.loads(bad)["error"])
        self.assertIn("\"jpeg\", \"png\" or \"none\"", json.loads(bad)["error"])

    def test_a_remote_bind_needs_a_token_and_checks_it(self):
        r = subprocess.run([SFAE, "serve", "--port", "0", "--bind", "0.0.0.0", "--duration", "1"],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 1)
        self.assertIn("needs --token-file", r.stderr)
        with tempfile.TemporaryDirectory() as d:
            token = os.path.join(d, "token")
            pathlib.Path(token).write_text("s3cret-token-0123456789\n")
            server = Server("--bind", "0.0.0.0", "--token-file", token)
            url = server.url.replace("0.0.0.0", "127.0.0.1")

            async def attempt(suffix):
                try:
                    async with websockets.connect(url + suffix) as ws:
                        return await ws.recv()
                except websockets.InvalidStatusCode as e:
                    return e.status_code

            self.assertEqual(asyncio.run(attempt("")), 401)
            self.assertEqual(asyncio.run(attempt("?token=wrong")), 401)
            self.assertIn("\"protocol\": 1", asyncio.run(attempt("?token=s3cret-token-0123456789")))
            server.stop()


if __name__ == "__main__":
    unittest.main()
