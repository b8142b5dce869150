// SPDX-License-Identifier: MIT
#pragma once

#include <osg/GraphicsContext>
#include <osg/ref_ptr>

#include <string>

namespace osgPov::headless
{

/// How a window-less GL context is made (shared/docs/headless.md).
enum class Backend
{
    OSMesa, ///< Mesa's off-screen software renderer (llvmpipe); works everywhere, the default
    Egl     ///< EGL surfaceless platform with a pbuffer: a GPU where the driver offers one
};

/// "osmesa" / "egl" → Backend; false for anything else.
bool parseBackend(const std::string& name, Backend& backend);
const char* backendName(Backend backend);

/// A compatibility-profile GL context of W×H pixels (RGBA8, depth 24, stencil 8) wrapped as an
/// osg::GraphicsContext: makeCurrent binds it, swapBuffers is glFinish. nullptr and `error`
/// set when the platform offers no such context.
osg::ref_ptr<osg::GraphicsContext> createHeadlessContext(Backend backend, int width, int height,
                                                         std::string& error);

/// The glibc malloc settings that keep llvmpipe frames from drowning in page faults
/// (headless.md: 2–4× faster frames). Call once, early, in a rendering process.
void applyRendererMallocSettings();

} // namespace osgPov::headless
