// SIGINT/SIGTERM during long runs: the frame loop polls the flag and stops at a frame boundary,
// so no output file is left half-written (each one is also written atomically).
#pragma once

namespace sfae::app
{

/// Installs the handlers (idempotent). While installed, a first signal sets the flag; a second
/// one falls back to the default action so a stuck run can still be killed.
void installInterruptHandlers();
/// True once SIGINT or SIGTERM arrived.
bool interrupted();
/// The signal number that interrupted the run, 0 if none.
int interruptSignal();

} // namespace sfae::app
