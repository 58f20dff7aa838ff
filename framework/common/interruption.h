#pragma once

// A process-wide request to stop. The caper command-line tool sets it from its SIGINT and
// SIGTERM handlers; the long computations check it and stop as at one of their limits (Ipopt's
// iterations return with User_Requested_Stop, the jump simulation's monitor stops the run as
// "interrupted"), so that the command still writes, atomically, what it has and says where it
// stopped. A program that never requests a stop is not affected.

namespace caper {

/// Requests a stop on behalf of `signal_number` (async-signal-safe: a handler may call it).
void RequestStop(int signal_number);
/// Whether a stop was requested (a relaxed atomic load: cheap enough for a 10 kHz loop).
bool StopRequested();
/// The signal that requested the stop, 0 if none.
int StopSignal();
/// Routes SIGINT and SIGTERM to RequestStop; a second one of either, more than a second after the
/// first, ends the process at once (the default action), for a computation that does not check.
void InstallStopHandlers();

}  // namespace caper
