// SPDX-License-Identifier: MIT
#pragma once

namespace osgPov::compare
{

/// Milliseconds since this process started, as the kernel counts it (/proc/self/stat, 10 ms
/// resolution), so cold-start figures include exec and dynamic loading.
double millisecondsSinceProcessStart();

} // namespace osgPov::compare
