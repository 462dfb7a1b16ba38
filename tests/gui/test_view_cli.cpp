// `sfae view` as a user runs it: the real executable under this test's X server, driven by real
// X events sent to its window, as a window manager or the keyboard would. Shows that the
// viewer's own event loop (widgets/sfaeViewerInteractor.cpp) dispatches X events and ends on
// the quit key and on the window's close button, with exit status 0.
#include "../unit/cli_runner.h"
#include "sfaeWavFile.h"

#include <gtest/gtest.h>

#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;

namespace
{

/// Tests share one X server and run in parallel, so a window listed by XQueryTree may be gone
/// by the time its name is asked for; Xlib's default handler would end this process on that
/// BadWindow. Errors about other clients' windows are not this test's business.
int ignoreXError(Display*, XErrorEvent*)
{
  return 0;
}

/// A top-level window of the display whose title contains `token`, or 0.
Window findWindow(Display* display, const std::string& token)
{
  XSetErrorHandler(ignoreXError);
  Window root = DefaultRootWindow(display), parent = 0, *children = nullptr;
  unsigned int count = 0;
  Window found = 0;
  if (!XQueryTree(display, root, &root, &parent, &children, &count)) return 0;
  for (unsigned int i = 0; i < count && !found; ++i)
  {
    char* name = nullptr;
    if (XFetchName(display, children[i], &name) && name)
    {
      if (std::string(name).find(token) != std::string::npos) found = children[i];
      XFree(name);
    }
  }
  if (children) XFree(children);
  return found;
}

void sendKey(Display* display, Window window, const char* keysym)
{
  for (int type : {KeyPress, KeyRelease})
  {
    XEvent e{};
    e.xkey.type = type;
    e.xkey.display = display;
    e.xkey.window = window;
    e.xkey.root = DefaultRootWindow(display);
    e.xkey.keycode = XKeysymToKeycode(display, XStringToKeysym(keysym));
    e.xkey.same_screen = True;
    e.xkey.x = e.xkey.y = 10;
    XSendEvent(display, window, True, type == KeyPress ? KeyPressMask : KeyReleaseMask, &e);
  }
  XFlush(display);
}

/// What a window manager sends when the user clicks the window's close button.
void sendClose(Display* display, Window window)
{
  XEvent e{};
  e.xclient.type = ClientMessage;
  e.xclient.window = window;
  e.xclient.message_type = XInternAtom(display, "WM_PROTOCOLS", False);
  e.xclient.format = 32;
  e.xclient.data.l[0] = static_cast<long>(XInternAtom(display, "WM_DELETE_WINDOW", False));
  e.xclient.data.l[1] = CurrentTime;
  XSendEvent(display, window, False, NoEventMask, &e);
  XFlush(display);
}

struct ViewRun
{
  bool windowSeen = false;
  int status = -1; // exit status, or -1 when it did not end in time (then it was killed)
  std::string err;
};

/// Starts `sfae view` on a FAP file of its own (with `extra` arguments), waits for its window, does
/// `act` to it and waits up to 20 s for the viewer to end.
template <class Act>
ViewRun runView(const std::string& tag, Act act, const std::vector<std::string>& extra = {})
{
  const fs::path dir = sfae::test::scratchDir("view_" + tag);
  const std::string token = "viewquit" + tag + std::to_string(::getpid());
  const fs::path fap = dir / (token + ".fap");
  {
    // Two frames at 25 fps moving FAP 3 (open jaw); the viewer loops them.
    std::string mask;
    for (int f = 1; f <= 68; ++f)
      mask += std::string(f > 1 ? " " : "") + (f == 3 ? "1" : "0");
    std::ofstream(fap) << "2.1 " << token << " 25 2\n"
                       << mask << "\n0 100\n"
                       << mask << "\n1 200\n";
  }
  const fs::path errFile = dir / "stderr.txt";
  std::vector<std::string> args = {"view", "--fap", fap.string(), "--size", "640x360"};
  args.insert(args.end(), extra.begin(), extra.end());
  const pid_t pid = sfae::test::spawnSfae(args, errFile);
  ViewRun run;
  Display* display = XOpenDisplay(nullptr);
  if (!display)
  {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    return run;
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  Window window = 0;
  while (!window && std::chrono::steady_clock::now() < deadline)
  {
    window = findWindow(display, token);
    if (::waitpid(pid, nullptr, WNOHANG) == pid) break; // ended before it showed a window
    if (!window) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  run.windowSeen = window != 0;
  if (window)
  {
    std::this_thread::sleep_for(std::chrono::milliseconds(500)); // its loop is running
    act(display, window, pid);
  }
  int st = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  pid_t done = 0;
  while ((done = ::waitpid(pid, &st, WNOHANG)) == 0 && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (done == pid)
    run.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  else
  {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
  }
  XCloseDisplay(display);
  run.err = sfae::test::slurpFile(errFile);
  return run;
}

} // namespace

TEST(ViewCli, QuitKeyInTheWindowEndsTheViewer)
{
  const ViewRun run = runView("key", [](Display* d, Window w, pid_t) { sendKey(d, w, "q"); });
  ASSERT_TRUE(run.windowSeen) << "no window titled with the FAP file's name appeared: " << run.err;
  EXPECT_EQ(run.status, 0) << "the viewer did not end on 'q' (-1: still running after 20 s): "
                           << run.err;
}

TEST(ViewCli, CloseButtonEndsTheViewer)
{
  const ViewRun run = runView("close", [](Display* d, Window w, pid_t) { sendClose(d, w); });
  ASSERT_TRUE(run.windowSeen) << run.err;
  EXPECT_EQ(run.status, 0) << "the viewer did not end on the window manager's close request: "
                           << run.err;
}

TEST(ViewCli, OtherKeysKeepTheViewerRunning)
{
  bool runningAfterHelpKey = false;
  const ViewRun run = runView("other",
                              [&](Display* d, Window w, pid_t pid)
                              {
                                sendKey(d, w, "h"); // the key help: the viewer goes on
                                std::this_thread::sleep_for(std::chrono::seconds(1));
                                runningAfterHelpKey = ::waitpid(pid, nullptr, WNOHANG) == 0;
                                sendKey(d, w, "q");
                              });
  ASSERT_TRUE(run.windowSeen) << run.err;
  EXPECT_TRUE(runningAfterHelpKey) << run.err;
  EXPECT_EQ(run.status, 0) << run.err;
}

// With --audio the viewer plays the stream on the sound's clock (SDL's dummy driver here) and ends
// on its quit key like any other run; a sound as long as the stream is no warning.
TEST(ViewCli, PlaysWithItsSoundAndEndsOnTheQuitKey)
{
  ::setenv("SDL_AUDIODRIVER", "dummy", 1);
  const fs::path wav = sfae::test::scratchDir("view_audio") / "two_frames.wav";
  sfae::WavAudio a;
  a.samples.resize(std::size_t(0.08 * a.sampleRate)); // the two frames at 25 fps
  for (std::size_t i = 0; i < a.samples.size(); ++i)
    a.samples[i] = std::int16_t(6000 * std::sin(i * 0.2));
  sfae::writeWav(wav.string(), a);
  const ViewRun run =
      runView("audio",
              [](Display* d, Window w, pid_t)
              {
                std::this_thread::sleep_for(std::chrono::milliseconds(500)); // it plays and loops
                sendKey(d, w, "q");
              },
              {"--audio", wav.string()});
  ASSERT_TRUE(run.windowSeen) << run.err;
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err.find("warning"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find("error"), std::string::npos) << run.err;
}
