// sfae: the MPEG-4 Simple Facial Animation Engine command line.
#include "sfaeCommand.h"

#include <iostream>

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

int main(int argc, char** argv)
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
