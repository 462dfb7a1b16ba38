#include "sfaeProgress.h"

#include <cstdio>
#include <unistd.h>

namespace sfae::app
{

ProgressBar::ProgressBar(std::string label, long total)
    : Label(std::move(label)), Total(total > 0 ? total : 1), Terminal(::isatty(STDERR_FILENO)),
      Start(std::chrono::steady_clock::now()), LastDraw(Start - std::chrono::seconds(1))
{
}

void ProgressBar::update(long done)
{
  if (!this->Terminal) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < this->Total && now - this->LastDraw < std::chrono::milliseconds(50)) return;
  this->LastDraw = now;
  const int width = 30;
  const int filled = int(width * done / this->Total);
  const double secs = std::chrono::duration<double>(now - this->Start).count();
  const double rate = secs > 0 ? done / secs : 0;
  std::fprintf(stderr, "\r%s [%.*s%*s] %ld/%ld  %.1f frames/s", this->Label.c_str(), filled,
               "##############################", width - filled, "", done, this->Total, rate);
  std::fflush(stderr);
}

void ProgressBar::finish()
{
  if (this->Terminal) std::fprintf(stderr, "\n");
}

} // namespace sfae::app
