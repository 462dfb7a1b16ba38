// sfae: the MPEG-4 Simple Facial Animation Engine command line.
#include "sfaeCommand.h"

#include <iostream>

#if defined(__SANITIZE_ADDRESS__)
#define SFAE_WITH_LSAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SFAE_WITH_LSAN 1
#endif
#endif
#ifdef SFAE_WITH_LSAN
#include <sanitizer/lsan_interface.h>
#endif

namespace sfae::app
{
std::vector<CommandSetup>& commandRegistry()
{
  static std::vector<CommandSetup> registry;
  return registry;
}

int& exitStatus()
{
  static int status = 0;
  return status;
}
} // namespace sfae::app

namespace
{
int run(int argc, char** argv)
{
  CLI::App app{"SFAE: a Simple Facial Animation Engine (MPEG-4 Face Animation decoder and "
               "inspection tool)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "sfae 0.1.0");
  for (const auto& setup : sfae::app::commandRegistry())
    setup(app);
  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::ParseError& e)
  {
    // CLI11 prints the message; its own codes (105, 106, 109...) are replaced by the usual
    // "wrong command line" status 2, so scripts can tell a usage error (2) from bad input (1).
    return app.exit(e) == 0 ? 0 : 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "sfae: error: " << e.what() << "\n";
    return 1;
  }
  return sfae::app::exitStatus();
}
} // namespace

int main(int argc, char** argv)
{
  const int status = run(argc, argv);
#ifdef SFAE_WITH_LSAN
  // Under the sanitizers, look for leaks here, while the threads that libraries started (the
  // image plugin's OpenVDB brings a log4cplus pool) are idle. At exit they are being torn down
  // while LeakSanitizer stops the world, and its tracer has crashed on that (exit 1 after a
  // good render). The check at exit is then skipped; it would find the same blocks.
  __lsan_do_leak_check();
#endif
  return status;
}
