// A hook that long core loops poll so that a caller can stop them (Ctrl-C in Python).
//
// The core knows nothing of Python: the pybind11 module installs a check that takes the GIL,
// runs PyErr_CheckSignals and throws when a signal handler raised (KeyboardInterrupt). Without a
// hook, poll_interrupt() does nothing. The hook may be called from any thread, and must either
// return or throw.
#pragma once

namespace timejerk {

using InterruptCheck = void (*)();

/// Installs `check` (nullptr: none) for every later poll_interrupt(); returns the previous one.
InterruptCheck set_interrupt_check(InterruptCheck check);

/// Calls the installed check (which throws to abort the current operation), if any.
void poll_interrupt();

}  // namespace timejerk
