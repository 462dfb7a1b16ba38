// A one-line progress bar on stderr for batch runs; silent when stderr is not a terminal.
#pragma once

#include <chrono>
#include <string>

namespace sfae::app
{

class ProgressBar
{
public:
  ProgressBar(std::string label, long total);
  /// Reports `done` of `total` (redraws at most ~20 times a second).
  void update(long done);
  /// Ends the line.
  void finish();

private:
  std::string Label;
  long Total;
  bool Terminal;
  std::chrono::steady_clock::time_point Start, LastDraw;
};

} // namespace sfae::app
