// SPDX-License-Identifier: MIT
#include "ProcessClock.h"

#include <unistd.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>

namespace osgPov::compare
{

namespace
{

/// Fallback origin when /proc cannot be read: the earliest static initialisation.
const auto staticStart = std::chrono::steady_clock::now();

bool kernelStartSeconds(double& seconds)
{
    std::ifstream in("/proc/self/stat");
    std::string stat;
    if (!std::getline(in, stat))
    {
        return false;
    }
    // The command name (field 2) may hold spaces; fields after its ')' are plain.
    const std::size_t close = stat.rfind(')');
    if (close == std::string::npos)
    {
        return false;
    }
    std::istringstream fields(stat.substr(close + 2));
    std::string field;
    for (int i = 3; i <= 22 && fields >> field; ++i)
    {
        if (i == 22)
        {
            const long ticks = sysconf(_SC_CLK_TCK);
            seconds = std::stod(field) / static_cast<double>(ticks > 0 ? ticks : 100);
            return true;
        }
    }
    return false;
}

} // namespace

double millisecondsSinceProcessStart()
{
    double startSeconds = 0.0;
    timespec now{};
    if (kernelStartSeconds(startSeconds) && clock_gettime(CLOCK_BOOTTIME, &now) == 0)
    {
        const double nowSeconds = static_cast<double>(now.tv_sec) + now.tv_nsec * 1e-9;
        return (nowSeconds - startSeconds) * 1000.0;
    }
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - staticStart)
        .count();
}

} // namespace osgPov::compare
