#include "sfaeInterrupt.h"

#include <csignal>

namespace sfae::app
{
namespace
{
volatile std::sig_atomic_t gSignal = 0;

void onSignal(int sig)
{
  gSignal = sig;
  std::signal(sig, SIG_DFL);
}
} // namespace

void installInterruptHandlers()
{
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
}

bool interrupted()
{
  return gSignal != 0;
}
int interruptSignal()
{
  return gSignal;
}

} // namespace sfae::app
