// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

namespace osgPov::compare
{

/// How a child process ended and how long it took, wall clock.
struct ProcessResult
{
    bool started = false;
    int exitCode = -1;     ///< -1 when it did not exit normally (a signal, or killed on timeout)
    int signal = 0;        ///< the signal that ended it, 0 when it exited
    bool timedOut = false; ///< killed after the time limit
    double wallMs = 0.0;
};

/// Runs argv[0] (looked up in PATH) with its arguments, stdout and stderr appended to
/// `logPath`, stdin from /dev/null, and waits for it. With `timeoutSeconds` > 0 the child and
/// its process group are killed once that much wall time has passed. A non-empty
/// `workingDirectory` is the child's current folder (the log is opened before it moves there).
ProcessResult runProcess(const std::vector<std::string>& argv, const std::string& logPath,
                         double timeoutSeconds = 0.0, const std::string& workingDirectory = {});

/// The folder of the running executable (from /proc/self/exe), "" when unknown.
std::string executableDirectory();

/// `configured`, or povview beside the running executable when it is empty.
std::string povviewExecutable(const std::string& configured);

} // namespace osgPov::compare
