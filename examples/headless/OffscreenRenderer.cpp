// SPDX-License-Identifier: MIT
#include "OffscreenRenderer.h"

#include <osg/Camera>
#include <osgViewer/Viewer>

#include <algorithm>
#include <chrono>

namespace osgPov::headless
{

namespace
{

/// Reads the finished frame back into an image, only when asked.
class ReadbackCallback : public osg::Camera::DrawCallback
{
public:
    ReadbackCallback(osg::Image* image, int width, int height)
        : _image(image), _width(width), _height(height)
    {
    }
    void operator()(osg::RenderInfo&) const override
    {
        if (armed)
        {
            _image->readPixels(0, 0, _width, _height, GL_RGB, GL_UNSIGNED_BYTE);
            armed = false;
        }
    }
    mutable bool armed = false;

protected:
    ~ReadbackCallback() override = default;

private:
    osg::Image* _image;
    int _width;
    int _height;
};

double millisecondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

} // namespace

RenderOutput renderOffscreen(const RenderRequest& request,
                             const std::function<void()>& afterFirstFrame)
{
    RenderOutput out;
    osg::ref_ptr<osg::GraphicsContext> gc =
        createHeadlessContext(request.backend, request.width, request.height, out.error);
    if (!gc)
    {
        return out;
    }

    osgViewer::Viewer viewer;
    viewer.setThreadingModel(osgViewer::ViewerBase::SingleThreaded);
    viewer.setLightingMode(osg::View::NO_LIGHT); // every light is the scene's own
    viewer.setReleaseContextAtEndOfFrameHint(false);
    osg::Camera* camera = viewer.getCamera();
    camera->setGraphicsContext(gc.get());
    camera->setViewport(0, 0, request.width, request.height);
    // OSMesa draws into its single buffer; an EGL pbuffer has only a back buffer.
    const GLenum buffer = gc->getTraits()->doubleBuffer ? GL_BACK : GL_FRONT;
    camera->setDrawBuffer(buffer);
    camera->setReadBuffer(buffer);
    // The POV-Ray camera's eye space looks down +z: OSG must not guess near and far, and small
    // feature culling would misjudge sizes through this projection.
    camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
    camera->setCullingMode(osg::CullSettings::VIEW_FRUSTUM_SIDES_CULLING);
    camera->setProjectionMatrix(request.projection);
    camera->setViewMatrix(request.view);

    out.image = new osg::Image;
    osg::ref_ptr<ReadbackCallback> readback =
        new ReadbackCallback(out.image.get(), request.width, request.height);
    if (request.floatTarget)
    {
        // A frame buffer object with a float colour buffer, read back by OSG after each frame;
        // the 8-bit image is made from it, clamped, at the end.
        out.floatImage = new osg::Image;
        out.floatImage->allocateImage(request.width, request.height, 1, GL_RGBA, GL_FLOAT);
        out.floatImage->setInternalTextureFormat(GL_RGBA32F_ARB);
        camera->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
        camera->attach(osg::Camera::COLOR_BUFFER, out.floatImage.get());
        camera->attach(osg::Camera::DEPTH_BUFFER, GL_DEPTH_COMPONENT24);
        // The frame buffer object's own buffers: the window's GL_FRONT would be invalid.
        camera->setDrawBuffer(GL_NONE);
        camera->setReadBuffer(GL_NONE);
    }
    else
    {
        camera->setFinalDrawCallback(readback.get());
    }

    viewer.setSceneData(request.scene.get());
    viewer.realize();

    auto frame = [&]
    {
        camera->setViewMatrix(request.view); // no manipulator: the POV-Ray camera stays put
        viewer.frame();
    };

    readback->armed = true;
    const auto firstStart = std::chrono::steady_clock::now();
    frame();
    out.firstFrameMs = millisecondsSince(firstStart);
    if (afterFirstFrame)
    {
        afterFirstFrame();
    }

    for (int i = 0; i < request.frames; ++i)
    {
        const auto start = std::chrono::steady_clock::now();
        frame();
        out.frameMs.push_back(millisecondsSince(start));
    }
    if (!out.frameMs.empty())
    {
        std::vector<double> sorted = out.frameMs;
        std::sort(sorted.begin(), sorted.end());
        const std::size_t n = sorted.size();
        out.medianFrameMs = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
    }
    else
    {
        out.medianFrameMs = out.firstFrameMs;
    }
    if (out.floatImage)
    {
        out.image->allocateImage(request.width, request.height, 1, GL_RGB, GL_UNSIGNED_BYTE);
        const auto* in = reinterpret_cast<const float*>(out.floatImage->data());
        unsigned char* rgb = out.image->data();
        for (int i = 0; i < request.width * request.height; ++i)
        {
            for (int c = 0; c < 3; ++c)
            {
                const float v = in[4 * i + c];
                rgb[3 * i + c] = static_cast<unsigned char>(
                    v > 0.0f ? (v < 1.0f ? v * 255.0f + 0.5f : 255.0f) : 0.0f);
            }
        }
    }
    return out;
}

} // namespace osgPov::headless
