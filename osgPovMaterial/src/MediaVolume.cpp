// SPDX-License-Identifier: MIT
// MaterialLibrary::createMedia: POV-Ray's media inside a sphere or box, drawn by one triangle
// over the screen whose fragments march each pixel's ray through the container
// (shaders/pov_media.frag), composited over the framebuffer's copy.
#include <osgPovMaterial/MaterialLibrary>
#include <osgPovMaterial/ParamsRecord>

#include "BackToFrontBin.h"
#include "ScreenTriangle.h"
#include "ShaderPrefix.h"
#include "ShaderSources.h"
#include "TransparencyDraw.h"

#include <osg/Depth>
#include <osg/Program>
#include <osg/State>
#include <osg/Viewport>
#include <osgUtil/CullVisitor>

#include <algorithm>

namespace osgPovMaterial
{

namespace
{

/// Before the media are drawn: the framebuffer's colours (what lies behind, dimmed by them) and
/// depths (where the surfaces cut their rays), under the container's screen bound.
class MediaDraw : public osg::Drawable::DrawCallback
{
public:
    MediaDraw()
        : _colour(new BehindCopy(MaterialLibrary::behindUnit)),
          _depth(new BehindCopy(MaterialLibrary::insideUnit, true))
    {
    }
    void drawImplementation(osg::RenderInfo& renderInfo,
                            const osg::Drawable* drawable) const override
    {
        osg::State& state = *renderInfo.getState();
        const osg::Viewport* vp = state.getCurrentViewport();
        static const unsigned depthName = osg::Uniform::getNameID("povMediaDepthMap");
        const osg::Program::PerContextProgram* program = state.getLastAppliedProgramObject();
        if (!vp || !program || program->getUniformLocation(depthName) < 0)
        {
            drawable->drawImplementation(renderInfo); // compiled, not drawn into a view
            return;
        }
        // Only the pixels the container's bound covers: no ray outside them meets it.
        const WindowRect rect = screenRect(state, *drawable);
        if (rect.width <= 0 || rect.height <= 0)
        {
            return; // off screen
        }
        _depth->copy(state, rect.x, rect.y, rect.width, rect.height);
        _colour->copy(state, rect.x, rect.y, rect.width, rect.height);
        drawable->drawImplementation(renderInfo);
    }

private:
    osg::ref_ptr<BehindCopy> _colour;
    osg::ref_ptr<BehindCopy> _depth;
};

/// The screen triangle's bound for the back-to-front order: the container's, in the world.
struct ContainerBound : osg::Drawable::ComputeBoundingBoxCallback
{
    explicit ContainerBound(const osg::BoundingBox& box) : box(box) {}
    osg::BoundingBox computeBound(const osg::Drawable&) const override { return box; }
    osg::BoundingBox box;
};

/// The solids' uniforms (world → each solid's coordinates, its sphere or box) and defines.
void addSolids(osg::StateSet& ss, const MediaVolumeParams& volume)
{
    using Combine = MediaVolumeParams::Combine;
    if (volume.combine == Combine::Everywhere || volume.solids.empty())
    {
        ss.setDefine("POV_MEDIA_EVERYWHERE");
        return;
    }
    const std::size_t n = std::min<std::size_t>(volume.solids.size(), MediaVolumeParams::maxSolids);
    ss.setDefine("POV_MEDIA_SOLIDS", std::to_string(n));
    ss.setDefine("POV_MEDIA_COMBINE", std::to_string(static_cast<int>(volume.combine)));
    const int count = static_cast<int>(n);
    osg::ref_ptr<osg::Uniform> toLocal =
        new osg::Uniform(osg::Uniform::FLOAT_MAT4, "povMediaSolidToLocal", count);
    osg::ref_ptr<osg::Uniform> sphere =
        new osg::Uniform(osg::Uniform::FLOAT_VEC4, "povMediaSolidSphere", count);
    osg::ref_ptr<osg::Uniform> lo =
        new osg::Uniform(osg::Uniform::FLOAT_VEC4, "povMediaSolidMin", count);
    osg::ref_ptr<osg::Uniform> hi =
        new osg::Uniform(osg::Uniform::FLOAT_VEC3, "povMediaSolidMax", count);
    for (unsigned i = 0; i < n; ++i)
    {
        const MediaSolid& solid = volume.solids[i];
        toLocal->setElement(i, osg::Matrixf(osg::Matrixd::inverse(solid.toWorld)));
        sphere->setElement(i, osg::Vec4(solid.centre, solid.radius));
        // w: 1 for a box, 0 for a sphere
        lo->setElement(
            i, osg::Vec4(solid.boxMin, solid.shape == MediaSolid::Shape::Box ? 1.0f : 0.0f));
        hi->setElement(i, solid.boxMax);
    }
    ss.addUniform(toLocal.get());
    ss.addUniform(sphere.get());
    ss.addUniform(lo.get());
    ss.addUniform(hi.get());
}

/// POV-Ray's radiosity rays pass through media (`radiosity { media off }`, its default): the
/// gather's scene passes, which stand for those rays, do not draw them. A scene that hides a
/// bright shell of media from the radiosity so (camera/mesh_camera/demo_common.inc) lit every
/// surface with it instead.
class SkipInRadiosityPasses : public osg::NodeCallback
{
public:
    void operator()(osg::Node* node, osg::NodeVisitor* nv) override
    {
        auto* cv = dynamic_cast<osgUtil::CullVisitor*>(nv);
        const osg::Camera* camera = cv ? cv->getCurrentCamera() : nullptr;
        bool radiosity = false;
        if (camera && camera->getUserValue(radiosityPassKey, radiosity) && radiosity)
        {
            return;
        }
        traverse(node, nv);
    }
};

} // namespace

osg::BoundingBox worldBound(const MediaVolumeParams& volume)
{
    osg::BoundingBox box;
    for (const MediaSolid& solid : volume.solids)
    {
        const osg::Vec3 r(solid.radius, solid.radius, solid.radius);
        const bool sphere = solid.shape == MediaSolid::Shape::Sphere;
        const osg::Vec3 lo = sphere ? solid.centre - r : solid.boxMin;
        const osg::Vec3 hi = sphere ? solid.centre + r : solid.boxMax;
        for (int i = 0; i < 8; ++i)
        {
            const osg::Vec3d corner(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                                    i & 4 ? hi.z() : lo.z());
            box.expandBy(corner * solid.toWorld);
        }
        if (volume.combine == MediaVolumeParams::Combine::Difference)
        {
            break; // inside the first solid
        }
    }
    return box;
}

void MaterialLibrary::addMediaDensities(osg::StateSet& ss, osg::Program& program,
                                        const std::vector<MediaParams>& all)
{
    // povMediaDensity(m, p): media m's densities multiplied, each patterned one by its own copy
    // of the pattern code (prefix povD<m>x<k>).
    std::string dispatcher = "#version 120\n";
    std::vector<std::string> guards;
    std::string body;
    for (std::size_t m = 0; m < all.size(); ++m)
    {
        const MediaParams& media = all[m];
        body += std::string(m == 0 ? "    if" : "    else if") + " (m == " + std::to_string(m) +
                ")\n    {\n";
        // Cheapest first (solid, then patterns without noise), each skipped where the
        // product is already zero: a spherical density bounds a crackle one's cost.
        std::vector<std::size_t> order(media.densities.size());
        for (std::size_t k = 0; k < order.size(); ++k)
        {
            order[k] = k;
        }
        const auto cost = [&](std::size_t k)
        {
            const PatternParams& p = media.densities[k].pattern;
            return p.kind == PatternParams::Kind::None ? 0 : p.needsNoise() ? 2 : 1;
        };
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return cost(a) < cost(b); });
        for (const std::size_t k : order)
        {
            const MediaParams::Density& density = media.densities[k];
            if (density.pattern.kind == PatternParams::Kind::None)
            {
                const osg::Vec3& c = density.solid;
                body += "        d *= vec3(" + std::to_string(c.x()) + ", " +
                        std::to_string(c.y()) + ", " + std::to_string(c.z()) + ");\n";
                continue;
            }
            const std::string prefix = "povD" + std::to_string(m) + "x" + std::to_string(k);
            for (const std::string& source : addPatternCopy(ss, density.pattern, prefix))
            {
                program.addShader(new osg::Shader(osg::Shader::FRAGMENT, source));
            }
            dispatcher += "uniform mat4 " + prefix + "PatternMatrix;\nvoid " + prefix +
                          "PatternPigmentAt(vec3 p, out vec3 rgb, out vec2 ft);\n";
            // Guarded: osgUtil's GLObjectsVisitor also compiles the program without its
            // StateSet's defines, and that copy must link too.
            const std::string guard = defineWithPrefix("POV_PATTERN", prefix);
            guards.push_back(guard);
            body += "#ifdef " + guard + "\n        if (d != vec3(0.0))\n        {\n            " +
                    prefix + "PatternPigmentAt((" + prefix +
                    "PatternMatrix * vec4(p, 1.0)).xyz, rgb, ft);\n            d *= rgb;\n"
                    "        }\n#endif\n";
        }
        body += "    }\n";
    }
    dispatcher += "vec3 povMediaDensity(int m, vec3 p)\n{\n    vec3 d = vec3(1.0);\n"
                  "    vec3 rgb;\n    vec2 ft;\n" +
                  body + "    return d;\n}\n";
    if (!guards.empty())
    {
        std::string pragma = "#pragma import_defines(";
        for (std::size_t g = 0; g < guards.size(); ++g)
        {
            pragma += (g == 0 ? "" : ", ") + guards[g];
        }
        dispatcher.insert(std::string("#version 120\n").size(), pragma + ")\n");
    }
    program.addShader(new osg::Shader(osg::Shader::FRAGMENT, dispatcher));
}

osg::ref_ptr<osg::Geode> MaterialLibrary::createMedia(const MediaVolumeParams& volume)
{
    osg::ref_ptr<osg::StateSet> ss = new osg::StateSet;
    osg::ref_ptr<osg::Program> program = new osg::Program;
    program->setName("osgPovMaterial media");
    program->addShader(new osg::Shader(osg::Shader::VERTEX, shaders::pov_media_vert));
    program->addShader(new osg::Shader(osg::Shader::FRAGMENT, shaders::pov_media_frag));
    program->addShader(new osg::Shader(osg::Shader::FRAGMENT, shaders::pov_common_glsl));
    program->addShader(new osg::Shader(osg::Shader::FRAGMENT, shaders::pov_light_glsl));
    program->addShader(new osg::Shader(osg::Shader::FRAGMENT, shaders::pov_transparency_frag));
    program->addShader(fogNoiseShader());
    ss->setAttributeAndModes(program.get(), osg::StateAttribute::ON);
    ss->setDefine("POV_TRANSPARENT"); // pov_transparency.frag's povDecodeOutput

    const std::size_t count = std::max<std::size_t>(volume.media.size(), 1);
    ss->setDefine("POV_MEDIA_COUNT", std::to_string(count));
    addSolids(*ss, volume);
    ss->addUniform(
        new osg::Uniform("povMediaToObject", osg::Matrixf(osg::Matrixd::inverse(volume.toWorld))));
    ss->addUniform(
        new osg::Uniform("povMediaSteps", static_cast<float>(std::max(volume.steps, 1))));
    ss->addUniform(new osg::Uniform("povMediaDepthMap", static_cast<int>(insideUnit)));
    ss->addUniform(new osg::Uniform("povBehindMap", static_cast<int>(behindUnit)));

    const auto array = [&](const char* name, osg::Uniform::Type type)
    {
        osg::ref_ptr<osg::Uniform> u = new osg::Uniform(type, name, static_cast<int>(count));
        ss->addUniform(u.get());
        return u;
    };
    osg::ref_ptr<osg::Uniform> emission = array("povMediaEmission", osg::Uniform::FLOAT_VEC3);
    osg::ref_ptr<osg::Uniform> extinction = array("povMediaExtinction", osg::Uniform::FLOAT_VEC3);
    osg::ref_ptr<osg::Uniform> scattering = array("povMediaScattering", osg::Uniform::FLOAT_VEC3);
    osg::ref_ptr<osg::Uniform> phase = array("povMediaPhase", osg::Uniform::FLOAT_VEC2);
    bool scatters = false;
    for (std::size_t m = 0; m < volume.media.size(); ++m)
    {
        const MediaParams& media = volume.media[m];
        const unsigned i = static_cast<unsigned>(m);
        emission->setElement(i, media.emission);
        extinction->setElement(i, media.absorption + media.scattering * media.extinction);
        scattering->setElement(i, media.scattering);
        phase->setElement(i,
                          osg::Vec2(static_cast<float>(media.scatteringType), media.eccentricity));
        scatters = scatters || media.scattering != osg::Vec3();
    }
    addMediaDensities(*ss, *program, volume.media);

    if (scatters && _lightCount > 0)
    {
        ss->setDefine("POV_MEDIA_SCATTERING");
        osg::ref_ptr<osg::Uniform> on =
            new osg::Uniform(osg::Uniform::FLOAT, "povMediaLightScatters", _lightCount);
        for (int l = 0; l < _lightCount; ++l)
        {
            const std::size_t at = static_cast<std::size_t>(l);
            on->setElement(static_cast<unsigned>(l),
                           at < volume.lightScatters.size() && !volume.lightScatters[at] ? 0.0f
                                                                                         : 1.0f);
        }
        ss->addUniform(on.get());
    }

    // After the opaque surfaces and the sky, before the see-through ones (whose depths would
    // cut the rays, the container's own among them), back to front by the container's bound;
    // over whatever is drawn, leaving the depths as they are.
    // The atmosphere's before any container's: it lies behind them as well as in front.
    const bool atmosphere = volume.combine == MediaVolumeParams::Combine::Everywhere;
    ss->setRenderBinDetails(atmosphere ? mediaBin - 1 : mediaBin,
                            atmosphere ? "RenderBin" : backToFrontBinName());
    ss->setAttributeAndModes(new osg::Depth(osg::Depth::ALWAYS, 0.0, 1.0, false),
                             osg::StateAttribute::ON);
    ss->setMode(GL_CULL_FACE, osg::StateAttribute::OFF);

    osg::ref_ptr<osg::Geometry> triangle = createScreenTriangle();
    if (!atmosphere)
    {
        // Culled, sorted and its pixels copied by the container's bound.
        triangle->setComputeBoundingBoxCallback(new ContainerBound(worldBound(volume)));
        triangle->setCullingActive(true);
    }
    // No display list: one would record the copies once instead of making them every frame.
    triangle->setUseDisplayList(false);
    triangle->setUseVertexBufferObjects(true);
    triangle->setDrawCallback(new MediaDraw);
    triangle->setStateSet(ss.get());
    triangle->dirtyBound();

    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->setName("media");
    geode->addDrawable(triangle.get());
    geode->setCullingActive(!atmosphere);
    geode->setCullCallback(new SkipInRadiosityPasses);
    return geode;
}

} // namespace osgPovMaterial
