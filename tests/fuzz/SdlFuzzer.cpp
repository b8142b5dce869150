// SPDX-License-Identifier: MIT
// libFuzzer entry for the SDL front end: any bytes must parse or stop with a diagnostic, never
// crash, hang or leak. Limits are small so that one input runs in milliseconds.
#include "sdl/Parse.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    osgPov::sdl::ParseOptions options;
    options.limits.loopIterations = 20000;
    options.limits.macroDepth = 40;
    options.limits.includeDepth = 8;
    options.limits.arrayElements = 100000;
    options.limits.seconds = 5.0;
    options.sceneFolder = "/nonexistent"; // includes resolve only in POV-Ray's include folder
    osgPov::scene::SourceManager sources;
    osgPov::scene::CollectingSink sink;
    osgPov::sdl::parseSceneText("fuzz.pov", std::string(reinterpret_cast<const char*>(data), size),
                                options, sources, sink);
    return 0;
}
