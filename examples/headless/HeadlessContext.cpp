// SPDX-License-Identifier: MIT
#include "HeadlessContext.h"

#include <GL/osmesa.h>
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <malloc.h>

#include <vector>

namespace osgPov::headless
{

namespace
{

/// The parts every window-less context shares: traits, its own osg::State and context id,
/// nothing to realize, and swapBuffers as glFinish so frame timing includes the GPU work.
class HeadlessGraphicsContext : public osg::GraphicsContext
{
public:
    HeadlessGraphicsContext(int width, int height)
    {
        _traits = new Traits;
        _traits->width = width;
        _traits->height = height;
        _traits->red = _traits->green = _traits->blue = _traits->alpha = 8;
        _traits->depth = 24;
        _traits->stencil = 8;
        _traits->doubleBuffer = false;
        _traits->pbuffer = true;
        setState(new osg::State);
        getState()->setGraphicsContext(this);
        getState()->setContextID(osg::GraphicsContext::createNewContextID());
    }

    bool realizeImplementation() override
    {
        _realized = valid();
        return _realized;
    }
    bool isRealizedImplementation() const override { return _realized; }
    bool makeContextCurrentImplementation(osg::GraphicsContext*) override
    {
        return makeCurrentImplementation();
    }
    void bindPBufferToTextureImplementation(GLenum) override {}
    void swapBuffersImplementation() override { glFinish(); }

protected:
    bool _realized = false;
};

class OSMesaGraphicsContext : public HeadlessGraphicsContext
{
public:
    OSMesaGraphicsContext(int width, int height)
        : HeadlessGraphicsContext(width, height),
          _buffer(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4)
    {
        // A core profile renders black: OSG issues fixed-function calls (headless.md).
        const int attributes[] = {OSMESA_FORMAT,
                                  OSMESA_RGBA,
                                  OSMESA_DEPTH_BITS,
                                  24,
                                  OSMESA_STENCIL_BITS,
                                  8,
                                  OSMESA_PROFILE,
                                  OSMESA_COMPAT_PROFILE,
                                  0};
        _context = OSMesaCreateContextAttribs(attributes, nullptr);
    }

    bool valid() const override { return _context != nullptr; }
    bool makeCurrentImplementation() override
    {
        return _context && OSMesaMakeCurrent(_context, _buffer.data(), GL_UNSIGNED_BYTE,
                                             _traits->width, _traits->height);
    }
    bool releaseContextImplementation() override { return true; }
    void closeImplementation() override
    {
        if (_context)
        {
            OSMesaDestroyContext(_context);
            _context = nullptr;
        }
        _realized = false;
    }

protected:
    ~OSMesaGraphicsContext() override { closeImplementation(); }

private:
    OSMesaContext _context = nullptr;
    std::vector<unsigned char> _buffer;
};

class EglGraphicsContext : public HeadlessGraphicsContext
{
public:
    EglGraphicsContext(int width, int height, std::string& error)
        : HeadlessGraphicsContext(width, height)
    {
        _traits->doubleBuffer = true; // EGL pbuffers render to their back buffer
        auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
            eglGetProcAddress("eglGetPlatformDisplayEXT"));
        if (!getPlatformDisplay)
        {
            error = "EGL: eglGetPlatformDisplayEXT is not available";
            return;
        }
        _display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (_display == EGL_NO_DISPLAY || !eglInitialize(_display, nullptr, nullptr))
        {
            error = "EGL: no surfaceless display";
            _display = EGL_NO_DISPLAY;
            return;
        }
        eglBindAPI(EGL_OPENGL_API);
        const EGLint configAttributes[] = {EGL_SURFACE_TYPE,
                                           EGL_PBUFFER_BIT,
                                           EGL_RENDERABLE_TYPE,
                                           EGL_OPENGL_BIT,
                                           EGL_RED_SIZE,
                                           8,
                                           EGL_GREEN_SIZE,
                                           8,
                                           EGL_BLUE_SIZE,
                                           8,
                                           EGL_ALPHA_SIZE,
                                           8,
                                           EGL_DEPTH_SIZE,
                                           24,
                                           EGL_STENCIL_SIZE,
                                           8,
                                           EGL_NONE};
        EGLConfig config = nullptr;
        EGLint count = 0;
        if (!eglChooseConfig(_display, configAttributes, &config, 1, &count) || count < 1)
        {
            error = "EGL: no RGBA8/depth24 pbuffer config with desktop OpenGL";
            return;
        }
        const EGLint contextAttributes[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                            EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE};
        _context = eglCreateContext(_display, config, EGL_NO_CONTEXT, contextAttributes);
        const EGLint surfaceAttributes[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
        _surface = eglCreatePbufferSurface(_display, config, surfaceAttributes);
        if (_context == EGL_NO_CONTEXT || _surface == EGL_NO_SURFACE)
        {
            error = "EGL: cannot create a compatibility-profile context and pbuffer";
        }
    }

    bool valid() const override { return _context != EGL_NO_CONTEXT && _surface != EGL_NO_SURFACE; }
    bool makeCurrentImplementation() override
    {
        return valid() && eglMakeCurrent(_display, _surface, _surface, _context);
    }
    bool releaseContextImplementation() override
    {
        return _display != EGL_NO_DISPLAY &&
               eglMakeCurrent(_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    void closeImplementation() override
    {
        if (_display != EGL_NO_DISPLAY)
        {
            eglMakeCurrent(_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            if (_surface != EGL_NO_SURFACE)
            {
                eglDestroySurface(_display, _surface);
            }
            if (_context != EGL_NO_CONTEXT)
            {
                eglDestroyContext(_display, _context);
            }
            eglTerminate(_display);
        }
        _surface = EGL_NO_SURFACE;
        _context = EGL_NO_CONTEXT;
        _display = EGL_NO_DISPLAY;
        _realized = false;
    }

protected:
    ~EglGraphicsContext() override { closeImplementation(); }

private:
    EGLDisplay _display = EGL_NO_DISPLAY;
    EGLContext _context = EGL_NO_CONTEXT;
    EGLSurface _surface = EGL_NO_SURFACE;
};

} // namespace

bool parseBackend(const std::string& name, Backend& backend)
{
    if (name == "osmesa")
    {
        backend = Backend::OSMesa;
        return true;
    }
    if (name == "egl")
    {
        backend = Backend::Egl;
        return true;
    }
    return false;
}

const char* backendName(Backend backend)
{
    return backend == Backend::Egl ? "egl" : "osmesa";
}

osg::ref_ptr<osg::GraphicsContext> createHeadlessContext(Backend backend, int width, int height,
                                                         std::string& error)
{
    osg::ref_ptr<osg::GraphicsContext> gc;
    if (backend == Backend::Egl)
    {
        gc = new EglGraphicsContext(width, height, error);
    }
    else
    {
        gc = new OSMesaGraphicsContext(width, height);
        if (!gc->valid())
        {
            error = "OSMesa: cannot create a compatibility-profile context";
        }
    }
    if (!gc->valid())
    {
        return nullptr;
    }
    return gc;
}

void applyRendererMallocSettings()
{
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_TOP_PAD, 64 << 20);
}

} // namespace osgPov::headless
