// SPDX-License-Identifier: MIT
#include "SceneExport.h"

#include "CameraExport.h"
#include "LightExport.h"
#include "MeshExport.h"
#include "SdlText.h"
#include "TextureExport.h"

#include <osgPovMaterial/ParamsRecord>
#include <osgShadowExt/ShadowAtlas>

#include <osg/Camera>
#include <osg/ClearNode>
#include <osg/Geode>
#include <osg/LOD>
#include <osg/LightSource>
#include <osg/Switch>
#include <osg/Transform>
#include <osgDB/FileNameUtils>
#include <osgShadow/ShadowedScene>

#include <algorithm>
#include <cmath>
#include <map>

namespace osgPov::writer
{

namespace
{

using osgPovMaterial::MaterialParams;
using osgPovMaterial::paramsOf;
using osgPovMaterial::SceneShading;
using osgPovMaterial::SkyParams;

/// OSG's right-handed Z-up world to POV-Ray's left-handed Y-up one: (x, y, z) → (x, z, y).
/// Its determinant is −1, which is the change of handedness itself.
const osg::Matrixd zUpToPov(1, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 1);

/// Whether the material draws one cell or entry of a checker or map of textures.
bool isEntry(const MaterialParams& p)
{
    return p.selectCell >= 0 || p.selectMap.kind != osgPovMaterial::PatternParams::Kind::None ||
           p.selectWeight >= 0.0f;
}

/// One surface: a geometry and the drawables that draw it again (texture layers and map
/// entries share its vertex array), with what reaches it from above.
struct Surface
{
    std::vector<const osg::Geometry*> passes;
    osg::Matrixd toWorld;
    std::vector<const osg::StateSet*> path; ///< root first, the geometry's own last
    bool noShadow = false;
    bool noImage = false;
};

struct StockLight
{
    const osg::Light* light = nullptr;
    osg::Matrixd toWorld;
};

/// Walks the graph the way the main camera sees it.
class GraphCollector
{
public:
    explicit GraphCollector(ExportWarnings& warnings) : _warnings(warnings) {}

    void visit(const osg::Node& node, const osg::Matrixd& toWorld,
               std::vector<const osg::StateSet*>& path, bool noShadow, bool noImage)
    {
        if (node.getNodeMask() == 0)
        {
            return;
        }
        if (_shadowed)
        {
            noShadow = noShadow || (node.getNodeMask() & _castsMask) == 0;
            noImage = noImage || (node.getNodeMask() & _receivesMask) == 0;
        }
        if (const auto* camera = dynamic_cast<const osg::Camera*>(&node))
        {
            visitCamera(*camera, toWorld, path, noShadow, noImage);
            return;
        }
        path.push_back(node.getStateSet());
        collectStateLights(node.getStateSet(), toWorld);
        if (!shading && node.getStateSet())
        {
            shading = paramsOf<SceneShading>(node.getStateSet());
        }
        osg::Matrixd m = toWorld;
        if (const auto* transform = node.asTransform())
        {
            if (transform->getReferenceFrame() != osg::Transform::RELATIVE_RF)
            {
                m.makeIdentity();
            }
            transform->computeLocalToWorldMatrix(m, nullptr);
        }
        if (const auto* lightSource = dynamic_cast<const osg::LightSource*>(&node))
        {
            if (lightSource->getLight())
            {
                const bool absolute =
                    lightSource->getReferenceFrame() == osg::LightSource::ABSOLUTE_RF;
                lights.push_back({lightSource->getLight(), absolute ? osg::Matrixd() : m});
            }
        }
        if (const auto* shadowed = dynamic_cast<const osgShadow::ShadowedScene*>(&node))
        {
            enterShadowedScene(*shadowed);
        }
        if (const auto* geode = node.asGeode())
        {
            visitGeode(*geode, m, path, noShadow, noImage);
        }
        else if (const auto* sw = node.asSwitch())
        {
            for (unsigned i = 0; i < sw->getNumChildren(); ++i)
            {
                if (sw->getValue(i))
                {
                    visit(*sw->getChild(i), m, path, noShadow, noImage);
                }
            }
        }
        else if (const auto* lod = dynamic_cast<const osg::LOD*>(&node))
        {
            // The most detailed child: the one drawn nearest the eye.
            unsigned best = 0;
            for (unsigned i = 1; i < lod->getNumChildren() && i < lod->getNumRanges(); ++i)
            {
                if (lod->getMinRange(i) < lod->getMinRange(best))
                {
                    best = i;
                }
            }
            if (lod->getNumChildren() > 0)
            {
                visit(*lod->getChild(best), m, path, noShadow, noImage);
            }
        }
        else if (const auto* group = node.asGroup())
        {
            for (unsigned i = 0; i < group->getNumChildren(); ++i)
            {
                visit(*group->getChild(i), m, path, noShadow, noImage);
            }
        }
        path.pop_back();
    }

    std::vector<Surface> surfaces;
    std::vector<StockLight> lights;
    const SceneShading* shading = nullptr;
    const SkyParams* sky = nullptr;
    const osgShadowExt::ShadowAtlas* atlas = nullptr;
    /// The first camera in the graph that draws into the view (nested, absolute).
    const osg::Camera* viewCamera = nullptr;
    bool projectionScreen = false;

private:
    void visitCamera(const osg::Camera& camera, const osg::Matrixd& toWorld,
                     std::vector<const osg::StateSet*>& path, bool noShadow, bool noImage)
    {
        // Render-to-texture passes (mirrors, shadow maps, cube faces) are no part of the view,
        // but for the faces a camera no matrix draws sees the scene through: one holds it all.
        if (camera.getRenderOrder() != osg::Camera::NESTED_RENDER)
        {
            bool face = false;
            if (camera.getUserValue(osgPovMaterial::projectionFaceKey, face) && face &&
                !_faceVisited)
            {
                _faceVisited = true;
                for (unsigned i = 0; i < camera.getNumChildren(); ++i)
                {
                    visit(*camera.getChild(i), osg::Matrixd(), path, noShadow, noImage);
                }
            }
            return;
        }
        if (camera.getReferenceFrame() != osg::Transform::RELATIVE_RF && !viewCamera)
        {
            viewCamera = &camera;
        }
        path.push_back(camera.getStateSet());
        collectStateLights(camera.getStateSet(), toWorld);
        osg::Matrixd m = toWorld;
        if (camera.getReferenceFrame() != osg::Transform::RELATIVE_RF)
        {
            m.makeIdentity(); // the camera's children are in world coordinates
        }
        for (unsigned i = 0; i < camera.getNumChildren(); ++i)
        {
            visit(*camera.getChild(i), m, path, noShadow, noImage);
        }
        path.pop_back();
    }

    void enterShadowedScene(const osgShadow::ShadowedScene& shadowed)
    {
        _shadowed = true;
        const osgShadow::ShadowSettings* settings = shadowed.getShadowSettings();
        if (settings)
        {
            _castsMask = settings->getCastsShadowTraversalMask();
            _receivesMask = settings->getReceivesShadowTraversalMask();
        }
        if (!atlas)
        {
            atlas = dynamic_cast<const osgShadowExt::ShadowAtlas*>(shadowed.getShadowTechnique());
        }
    }

    void visitGeode(const osg::Geode& geode, const osg::Matrixd& toWorld,
                    std::vector<const osg::StateSet*>& path, bool noShadow, bool noImage)
    {
        std::map<const osg::Array*, std::size_t> byVertices;
        for (unsigned i = 0; i < geode.getNumDrawables(); ++i)
        {
            const osg::Drawable* drawable = geode.getDrawable(i);
            const osg::Geometry* geometry = drawable ? drawable->asGeometry() : nullptr;
            if (!geometry)
            {
                if (drawable)
                {
                    _warnings.add(std::string("drawables that are no osg::Geometry (") +
                                  drawable->className() + ")");
                }
                continue;
            }
            bool screen = false;
            if (geometry->getUserValue(osgPovMaterial::screenTriangleKey, screen) && screen)
            {
                if (const SkyParams* s = paramsOf<SkyParams>(geometry->getStateSet()))
                {
                    sky = sky ? sky : s;
                }
                else
                {
                    projectionScreen = true;
                }
                continue;
            }
            const auto known = byVertices.find(geometry->getVertexArray());
            if (known != byVertices.end() && geometry->getVertexArray())
            {
                surfaces[known->second].passes.push_back(geometry);
                continue;
            }
            if (!byVertices.empty() && drawsAgain(*geometry, *surfaces.back().passes.front()))
            {
                surfaces.back().passes.push_back(geometry);
                continue;
            }
            byVertices[geometry->getVertexArray()] = surfaces.size();
            Surface s;
            s.passes.push_back(geometry);
            s.toWorld = toWorld;
            s.path = path;
            s.path.push_back(geometry->getStateSet());
            s.noShadow = noShadow;
            s.noImage = noImage;
            surfaces.push_back(std::move(s));
        }
    }

    /// Whether `geometry` draws the surface `first` drew again (a texture layer over it, or
    /// another cell or entry of its checker or map of textures), with vertices of its own.
    static bool drawsAgain(const osg::Geometry& geometry, const osg::Geometry& first)
    {
        const MaterialParams* p = paramsOf<MaterialParams>(geometry.getStateSet());
        const MaterialParams* f = paramsOf<MaterialParams>(first.getStateSet());
        return p && f && (p->layer > 0 || (isEntry(*p) && isEntry(*f)));
    }

    void collectStateLights(const osg::StateSet* ss, const osg::Matrixd& toWorld)
    {
        if (!ss)
        {
            return;
        }
        for (const auto& [type, attribute] : ss->getAttributeList())
        {
            if (type.first == osg::StateAttribute::LIGHT)
            {
                if (const auto* light = dynamic_cast<const osg::Light*>(attribute.first.get()))
                {
                    lights.push_back({light, toWorld});
                }
            }
        }
    }

    ExportWarnings& _warnings;
    bool _faceVisited = false;
    bool _shadowed = false;
    unsigned _castsMask = ~0u;
    unsigned _receivesMask = ~0u;
};

/// The working value of a displayed background colour under the scene's encoding.
osg::Vec3d workingBackground(const osg::Vec4& clear, const SceneShading* shading)
{
    osg::Vec3d c(clear.r(), clear.g(), clear.b());
    if (shading && !shading->gammaHandling)
    {
        return c;
    }
    if (shading && shading->workingIsSrgb)
    {
        return c;
    }
    const double power = shading ? shading->workingGamma : 1.0;
    const osg::Vec3d linear = srgbToLinear(c);
    return {std::pow(linear.x(), 1.0 / power), std::pow(linear.y(), 1.0 / power),
            std::pow(linear.z(), 1.0 / power)};
}

std::string headerText(const SceneShading* shading)
{
    std::string text = "// Written by osgPov's POV-Ray writer (osgdb_pov).\n";
    if (shading && !shading->gammaHandling)
    {
        // A legacy scene: POV-Ray writes working values as they are.
        return text + "#version 3.6;\nglobal_settings { ambient_light " +
               colour(osg::Vec3d(shading->ambientLight)) + " }\n";
    }
    text += shading && shading->legacyTransparency ? "#version 3.6;\n" : "#version 3.7;\n";
    text += "global_settings {\n  assumed_gamma ";
    text +=
        shading && shading->workingIsSrgb ? "srgb" : number(shading ? shading->workingGamma : 1.0);
    if (shading)
    {
        text += "\n  ambient_light " + colour(osg::Vec3d(shading->ambientLight));
    }
    return text + "\n}\n";
}

std::string fogText(const osgPovMaterial::FogParams& f)
{
    std::string text = "fog { fog_type " + std::string(f.ground ? "2" : "1") + " distance " +
                       number(f.distance) + " color " +
                       colour(osg::Vec3d(f.color), f.filter, f.transmit);
    if (f.ground)
    {
        text += " fog_offset " + number(f.offset) + " fog_alt " + number(f.alt) + " up " +
                vec3(osg::Vec3d(f.up));
    }
    if (f.turbulent)
    {
        text += " turbulence " + vec3(osg::Vec3d(f.turbulence)) + " octaves " +
                std::to_string(f.octaves) + " lambda " + number(f.lambda) + " omega " +
                number(f.omega) + " turb_depth " + number(f.turbDepth);
    }
    return text + " }\n";
}

std::string skyText(const SkyParams& sky, ExportContext& context)
{
    std::string text = "sky_sphere {\n";
    for (const osgPovMaterial::SkyLayer& layer : sky.layers)
    {
        text += "  " +
                pigmentText(layer.pigment, layer.filter, layer.transmit, layer.pattern, context) +
                "\n";
    }
    return text + "  emission " + colour(osg::Vec3d(sky.emission)) + "\n}\n";
}

/// The camera of a stock graph: the option's look-at, the graph's own camera, or where
/// osgviewer's home position puts it (looking along +y at the bound, z up).
void stockCamera(const GraphCollector& graph, const osg::Node& root, const WriteOptions& options,
                 osg::Matrixd& view, osg::Matrixd& projection)
{
    const double aspect = double(options.imageWidth) / double(options.imageHeight);
    double fovy = 30.0;
    if (options.camera)
    {
        const std::vector<double>& c = *options.camera;
        if (c.size() == 10)
        {
            fovy = c[9];
        }
        view = osg::Matrixd::lookAt(osg::Vec3d(c[0], c[1], c[2]), osg::Vec3d(c[3], c[4], c[5]),
                                    osg::Vec3d(c[6], c[7], c[8]));
    }
    else if (graph.viewCamera)
    {
        view = graph.viewCamera->getViewMatrix();
        projection = graph.viewCamera->getProjectionMatrix();
        return;
    }
    else
    {
        const osg::BoundingSphere bound = root.getBound();
        const osg::Vec3d centre = bound.valid() ? osg::Vec3d(bound.center()) : osg::Vec3d();
        const double radius = bound.valid() && bound.radius() > 0.0f ? bound.radius() : 1.0;
        const double distance = radius / std::sin(osg::DegreesToRadians(fovy / 2.0));
        view = osg::Matrixd::lookAt(centre - osg::Vec3d(0.0, distance, 0.0), centre,
                                    osg::Vec3d(0.0, 0.0, 1.0));
    }
    projection = osg::Matrixd::perspective(fovy, aspect, 1.0, 1000.0);
}

class SceneWriter
{
public:
    SceneWriter(const osg::Node& root, const WriteOptions& options, const std::string& imageBase)
        : _root(root), _options(options), _graph(_context.warnings)
    {
        std::vector<const osg::StateSet*> path;
        _graph.visit(root, osg::Matrixd(), path, false, false);
        _povGraph = root.getUserValue("povViewMatrix", _view) &&
                    root.getUserValue("povProjectionMatrix", _projection);
        _toPov = _povGraph ? osg::Matrixd() : zUpToPov;
        if (!imageBase.empty())
        {
            _context.saveImage = [this, imageBase](const osg::Image& picture)
            {
                const std::string name =
                    imageBase + "_image" + std::to_string(_images.size() + 1) + ".png";
                _images.emplace_back(name, new osg::Image(picture, osg::CopyOp::DEEP_COPY_ALL));
                return name;
            };
        }
        const SceneShading* shading = _povGraph ? _graph.shading : nullptr;
        if (shading && shading->gammaHandling)
        {
            _context.imageGamma =
                shading->workingIsSrgb ? std::string("srgb") : number(shading->workingGamma);
        }
    }

    SceneText write(const std::string& geometryInclude)
    {
        SceneText out;
        out.main = headerText(_povGraph ? _graph.shading : nullptr);
        out.main += cameraSection();
        out.main += lightSection();
        out.main += backgroundSection();
        const std::string objects = objectSection(out);
        if (_options.split)
        {
            out.geometry = "// Objects written by osgPov's POV-Ray writer (osgdb_pov).\n" + objects;
            out.main += "#include \"" + geometryInclude + "\"\n";
        }
        else
        {
            out.main += objects;
        }
        const osg::Vec3 povWavelength(0.70f, 0.52f, 0.48f); // POV-Ray 3.7's default
        if (_context.iridWavelength && *_context.iridWavelength != povWavelength)
        {
            out.main += "global_settings { irid_wavelength " +
                        colour(osg::Vec3d(*_context.iridWavelength)) + " }\n";
        }
        if (_context.waveCount != 0 && _context.waveCount != 10)
        {
            // povray counts the sources when it renders, so a second block after the objects
            // still holds for them.
            out.main +=
                "global_settings { number_of_waves " + std::to_string(_context.waveCount) + " }\n";
        }
        if (_graph.projectionScreen)
        {
            _context.warnings.add(
                "a camera drawn through a cube of views (written as perspective)");
        }
        out.warnings = _context.warnings.all();
        out.images = _images;
        return out;
    }

private:
    std::string cameraSection()
    {
        std::string projection;
        if (_povGraph && _root.getUserValue("povCameraProjection", projection))
        {
            return resolvedCamera(projection);
        }
        if (!_povGraph)
        {
            stockCamera(_graph, _root, _options, _view, _projection);
        }
        bool offCentre = false;
        std::string text = cameraText(_view, _projection, _toPov, offCentre);
        if (offCentre)
        {
            _context.warnings.add("an off-centre projection (written centred)");
        }
        return text;
    }

    /// The camera as the reader resolved it, from the values it kept on the root.
    std::string resolvedCamera(const std::string& projection)
    {
        osg::Vec3d location, direction, right, up;
        double angle = 90.0, vertical = 180.0;
        _root.getUserValue("povCameraLocation", location);
        _root.getUserValue("povCameraDirection", direction);
        _root.getUserValue("povCameraRight", right);
        _root.getUserValue("povCameraUp", up);
        _root.getUserValue("povCameraAngle", angle);
        _root.getUserValue("povCameraVerticalAngle", vertical);
        _graph.projectionScreen = false; // said exactly
        // Perspective and orthographic cameras hold their angle in the vectors already.
        const bool planar = projection == "perspective" || projection == "orthographic";
        std::string text = "camera { " + projection + "\n  location " + vec3(location) +
                           "\n  direction " + vec3(direction) + "\n  right " + vec3(right) +
                           "\n  up " + vec3(up);
        if (!planar)
        {
            text += "\n  angle " + number(angle);
        }
        if (projection == "spherical")
        {
            text += ", " + number(vertical);
        }
        return text + "\n}\n";
    }

    std::string lightSection()
    {
        std::string text;
        if (_povGraph && _graph.shading)
        {
            const auto* areas = _graph.atlas ? &_graph.atlas->getLights() : nullptr;
            for (std::size_t i = 0; i < _graph.shading->lights.size(); ++i)
            {
                const osgShadowExt::ShadowLight* area =
                    areas && i < areas->size() ? &(*areas)[i] : nullptr;
                text += lightText(_graph.shading->lights[i], area) + "\n";
            }
            for (const osgPovMaterial::FogParams& fog : _graph.shading->fogs)
            {
                text += fogText(fog);
            }
            return text;
        }
        const osg::BoundingSphere bound = _root.getBound();
        const osg::Vec3d centre =
            (bound.valid() ? osg::Vec3d(bound.center()) : osg::Vec3d()) * _toPov;
        const double reach = 10.0 * (bound.valid() ? bound.radius() : 1.0) + 1.0;
        for (const StockLight& light : _graph.lights)
        {
            text +=
                fixedFunctionLightText(*light.light, light.toWorld * _toPov, centre, reach) + "\n";
        }
        if (_graph.lights.empty())
        {
            // What osgviewer shows a graph without lights by: its head light, from the eye.
            osg::ref_ptr<osg::Light> head = new osg::Light;
            head->setPosition(osg::Vec4(0.0f, 0.0f, 1.0f, 0.0f));
            head->setDiffuse(osg::Vec4(0.8f, 0.8f, 0.8f, 1.0f));
            const osg::Matrixd eyeToWorld = osg::Matrixd::inverse(_view);
            text += "// osgviewer's head light\n" +
                    fixedFunctionLightText(*head, eyeToWorld * _toPov, centre, reach) + "\n";
        }
        return text;
    }

    std::string backgroundSection()
    {
        std::string text;
        if (const auto* clear = dynamic_cast<const osg::ClearNode*>(&_root))
        {
            const osg::Vec3d bg = _graph.sky && _povGraph
                                      ? osg::Vec3d(_graph.sky->background)
                                      : workingBackground(clear->getClearColor(),
                                                          _povGraph ? _graph.shading : nullptr);
            text += "background { " + colour(bg) + " }\n";
        }
        if (_graph.sky && _povGraph)
        {
            text += skyText(*_graph.sky, _context);
        }
        return text;
    }

    /// The textures (and interior, object modifiers) of a surface the reader built.
    std::string povMaterial(const Surface& s, const MaterialParams& first)
    {
        std::string text;
        std::vector<const MaterialParams*> cells[2]; // each cell's layers
        std::vector<const MaterialParams*> entries;  // of a texture map, or of average
        for (std::size_t k = 0; k < s.passes.size(); ++k)
        {
            const MaterialParams* p = paramsOf<MaterialParams>(s.passes[k]->getStateSet());
            if (!p)
            {
                continue;
            }
            if (p->selectCell == 0 || p->selectCell == 1)
            {
                cells[p->selectCell].push_back(p);
            }
            else if (isEntry(*p))
            {
                entries.push_back(p);
            }
            else if (k == 0 || p->layer > 0)
            {
                text += "\n  " + textureText(*p, _context);
            }
        }
        if (!cells[0].empty() && !cells[1].empty())
        {
            // A checker of textures; POV-Ray reads its entries in the checker's space too.
            const osg::Matrixf& toChecker = cells[0].front()->selectMatrix;
            const osg::Matrixf toGeometry = osg::Matrixf::inverse(toChecker);
            text = "\n  texture { checker " + cellTexture(cells[0], toGeometry) + " " +
                   cellTexture(cells[1], toGeometry) + checkerTransform(toChecker) + " }" + text;
        }
        else if (!cells[0].empty() || !cells[1].empty())
        {
            text =
                "\n  " + cellTexture(cells[0].empty() ? cells[1] : cells[0], osg::Matrixf()) + text;
        }
        if (!entries.empty())
        {
            text = "\n  " + textureMap(entries) + text;
        }
        const std::string interior = interiorText(first);
        if (!interior.empty())
        {
            text += "\n  " + interior;
        }
        if (first.doubleIlluminate)
        {
            text += "\n  double_illuminate";
        }
        return text;
    }

    /// One cell of a checker of textures: its texture, or its layers declared as one.
    std::string cellTexture(const std::vector<const MaterialParams*>& layers,
                            const osg::Matrixf& toGeometry)
    {
        if (layers.size() == 1)
        {
            return textureText(unselected(*layers.front(), toGeometry), _context);
        }
        const std::string name = "OsgPov_Texture" + std::to_string(++_declaredTextures);
        _textureDeclarations += "#declare " + name + " =";
        for (const MaterialParams* layer : layers)
        {
            _textureDeclarations += "\n  " + textureText(unselected(*layer, toGeometry), _context);
        }
        _textureDeclarations += "\n";
        return "texture { " + name + " }";
    }

    static std::string checkerTransform(const osg::Matrixf& toChecker)
    {
        const osg::Matrixd m(toChecker);
        return m.isIdentity() ? std::string() : " " + matrix(osg::Matrixd::inverse(m));
    }

    /// An entry's own material, without what selected it, in the space `toGeometry` leaves.
    static MaterialParams unselected(const MaterialParams& p, const osg::Matrixf& toGeometry)
    {
        MaterialParams m = inSpaceOf(p, toGeometry);
        m.selectCell = -1;
        m.selectMap = {};
        m.selectGate = {};
        m.selectWeight = -1.0f;
        m.layer = 0;
        return m;
    }

    /// The texture_map (or average) the entries were drawn from: each run's selecting pattern
    /// holds the map's values, with red 1 at the entries that run stands for.
    std::string textureMap(const std::vector<const MaterialParams*>& runs)
    {
        const MaterialParams& first = *runs.front();
        if (first.selectWeight < 0.0f &&
            first.selectMap.kind == osgPovMaterial::PatternParams::Kind::Image)
        {
            return materialMap(runs);
        }
        if (first.selectWeight >= 0.0f)
        {
            // Each run weighs weight / (the weights so far): the weights again, up to scale.
            std::vector<std::pair<float, std::string>> weighted;
            double sum = 0.0;
            for (const MaterialParams* run : runs)
            {
                const double share = std::min<double>(run->selectWeight, 1.0);
                const double w =
                    sum == 0.0 ? 1.0 : (share < 1.0 ? share * sum / (1.0 - share) : 1.0);
                sum += w;
                weighted.emplace_back(static_cast<float>(w),
                                      textureText(unselected(*run, osg::Matrixf()), _context));
            }
            return averageTextureText(weighted);
        }
        // A map in an entry of another: its runs are gated by the outer entry's weight.
        std::vector<const MaterialParams*> outer, inner;
        for (const MaterialParams* run : runs)
        {
            (run->selectGate.kind != osgPovMaterial::PatternParams::Kind::None ? inner : outer)
                .push_back(run);
        }
        if (outer.empty())
        {
            return textureText(unselected(first, osg::Matrixf()), _context);
        }
        const osgPovMaterial::PatternParams& map = outer.front()->selectMap;
        const osg::Matrixf geometryToMap = outer.front()->selectMatrix;
        // One inner map per outer entry that holds one: its runs share that entry's gate.
        std::vector<
            std::pair<const osgPovMaterial::PatternParams*, std::vector<const MaterialParams*>>>
            innerMaps;
        for (const MaterialParams* run : inner)
        {
            const auto same = [&](const auto& m) { return *m.first == run->selectGate; };
            auto it = std::find_if(innerMaps.begin(), innerMaps.end(), same);
            if (it == innerMaps.end())
            {
                innerMaps.push_back({&run->selectGate, {}});
                it = std::prev(innerMaps.end());
            }
            it->second.push_back(run);
        }
        std::vector<std::pair<const osgPovMaterial::PatternParams*, std::string>> gated;
        for (const auto& [gate, runsOfMap] : innerMaps)
        {
            gated.emplace_back(gate, mapOf(runsOfMap, geometryToMap));
        }
        const std::vector<std::pair<float, std::string>> entries = mapEntries(outer, gated);
        return textureMapText(map, geometryToMap, entries);
    }

    /// The material_map the runs were drawn from, each run's picture red where it lies: one
    /// picture whose stored red is the index of the run there (POV-Ray reads a picture
    /// without a palette so), the runs' textures in that order.
    std::string materialMap(const std::vector<const MaterialParams*>& runs)
    {
        const MaterialParams& first = *runs.front();
        const osg::Image* picture =
            first.selectMap.image ? first.selectMap.image->getImage() : nullptr;
        if (!picture || !_context.saveImage || runs.size() > 256)
        {
            return textureText(unselected(first, osg::Matrixf()), _context);
        }
        const int w = picture->s();
        const int h = picture->t();
        osg::ref_ptr<osg::Image> indices = new osg::Image;
        indices->allocateImage(w, h, 1, GL_RGB, GL_UNSIGNED_BYTE);
        std::fill(indices->data(), indices->data() + indices->getTotalSizeInBytes(), 0);
        for (std::size_t k = 0; k < runs.size(); ++k)
        {
            const osg::Image* weights =
                runs[k]->selectMap.image ? runs[k]->selectMap.image->getImage() : nullptr;
            if (!weights || weights->s() != w || weights->t() != h)
            {
                continue;
            }
            for (int row = 0; row < h; ++row)
            {
                // The node kit's texels start with the picture's top row; OSG writes the
                // bottom row first.
                const auto* from = reinterpret_cast<const float*>(weights->data(0, row));
                unsigned char* to = indices->data(0, h - 1 - row);
                for (int x = 0; x < w; ++x)
                {
                    if (from[4 * x] > 0.5f)
                    {
                        to[3 * x] = static_cast<unsigned char>(k);
                    }
                }
            }
        }
        const osg::Matrixf& toMap = first.selectMatrix;
        const osg::Matrixf toGeometry = osg::Matrixf::inverse(toMap);
        std::string text = "texture { material_map { png \"" + _context.saveImage(*indices) +
                           "\" map_type " + std::to_string(first.selectMap.imageMapping);
        for (const MaterialParams* run : runs)
        {
            text += "\n    " + textureText(unselected(*run, toGeometry), _context);
        }
        return text + " }" + checkerTransform(toMap) + " }";
    }

    /// Each entry of the map the runs were drawn from: its value, and the texture of the run
    /// whose weights are 1 there (or the text of the inner map whose gate, the weights of the
    /// outer entry that holds it, is 1 there; a clear texture where none is).
    std::vector<std::pair<float, std::string>> mapEntries(
        const std::vector<const MaterialParams*>& runs,
        const std::vector<std::pair<const osgPovMaterial::PatternParams*, std::string>>& gated)
    {
        const osgPovMaterial::PatternParams& map = runs.front()->selectMap;
        const osg::Matrixf toGeometry = osg::Matrixf::inverse(runs.front()->selectMatrix);
        std::vector<std::pair<float, std::string>> entries;
        for (std::size_t i = 0; i < map.colors.size(); ++i)
        {
            std::string texture = "texture { pigment { rgbt 1 } }";
            for (const MaterialParams* run : runs)
            {
                if (i < run->selectMap.colors.size() && run->selectMap.colors[i].r() == 1.0f)
                {
                    texture = textureText(unselected(*run, toGeometry), _context);
                }
            }
            for (const auto& [gate, text] : gated)
            {
                if (i < gate->colors.size() && gate->colors[i].r() == 1.0f)
                {
                    texture = text;
                }
            }
            entries.emplace_back(i < map.values.size() ? map.values[i] : 0.0f, texture);
        }
        return entries;
    }

    /// The map the runs of a map inside an entry of another draw, in the outer map's space.
    std::string mapOf(const std::vector<const MaterialParams*>& runs,
                      const osg::Matrixf& geometryToOuter)
    {
        const osgPovMaterial::PatternParams& map = runs.front()->selectMap;
        const osg::Matrixf geometryToMap = runs.front()->selectMatrix;
        const std::vector<std::pair<float, std::string>> entries = mapEntries(runs, {});
        // Read in the outer map's space: outer → geometry → this map.
        return textureMapText(map, osg::Matrixf::inverse(geometryToOuter) * geometryToMap, entries);
    }

    std::string imageFileFor(const std::string& file, SceneText& out)
    {
        if (!_options.copyImages)
        {
            return file;
        }
        const std::string name = osgDB::getSimpleFileName(file);
        bool known = false;
        for (const auto& copy : out.imageCopies)
        {
            known = known || copy.first == file;
        }
        if (!known)
        {
            out.imageCopies.emplace_back(file, name);
        }
        return name;
    }

    std::string objectSection(SceneText& out)
    {
        std::string declarations;
        std::string objects;
        std::map<std::pair<const osg::Geometry*, std::string>, std::string> declared;
        unsigned meshes = 0;
        for (const Surface& s : _graph.surfaces)
        {
            const osg::Geometry& geometry = *s.passes.front();
            const GeometryTriangles triangles = triangulate(geometry);
            for (const std::string& mode : triangles.skippedModes)
            {
                _context.warnings.add(mode + " (no surface in POV-Ray; skipped)");
            }
            if (triangles.nonFinite > 0)
            {
                _context.warnings.add("triangles with a NaN or infinite corner (skipped)");
            }
            if (triangles.outOfRange > 0)
            {
                _context.warnings.add(
                    "triangles whose indices lie past the vertex array (skipped)");
            }
            const MaterialParams* pov = paramsOf<MaterialParams>(geometry.getStateSet());
            std::string material;
            VertexColourTextures colours;
            std::string colourKey;
            if (pov)
            {
                material = povMaterial(s, *pov);
            }
            else
            {
                material = stockMaterial(s, geometry, colours, colourKey, out);
            }
            const auto key = std::make_pair(&geometry, colourKey);
            auto found = declared.find(key);
            if (found == declared.end())
            {
                std::string mesh = infinitePlaneText(geometry);
                if (mesh.empty())
                {
                    mesh = impostorSphereText(geometry);
                }
                if (mesh.empty())
                {
                    mesh = mesh2Text(geometry, triangles,
                                     colours.textures.empty() ? nullptr : &colours);
                }
                if (mesh.empty())
                {
                    continue;
                }
                const std::string name = "OsgPov_Mesh" + std::to_string(++meshes);
                declarations += "#declare " + name + " =\n" + mesh + "\n";
                found = declared.emplace(key, name).first;
            }
            objects += "object { " + found->second + material;
            if (s.noShadow)
            {
                objects += "\n  no_shadow";
            }
            if (s.noImage)
            {
                objects += "\n  no_image";
            }
            const osg::Matrixd toPov = s.toWorld * _toPov;
            if (!toPov.valid())
            {
                _context.warnings.add("objects under a NaN or infinite transform (skipped)");
                continue;
            }
            if (!toPov.isIdentity())
            {
                objects += "\n  " + matrix(toPov);
            }
            objects += "\n}\n";
        }
        return _textureDeclarations + declarations + objects;
    }

    std::string stockMaterial(const Surface& s, const osg::Geometry& geometry,
                              VertexColourTextures& colours, std::string& colourKey, SceneText& out)
    {
        FixedFunctionState state = fixedFunctionStateOf(s.path);
        if (!state.imageFile.empty())
        {
            state.imageFile = imageFileFor(state.imageFile, out);
        }
        const bool uvMapped = geometry.getTexCoordArray(0) != nullptr;
        const osg::Vec3 sceneAmbient(0.1f, 0.1f, 0.1f); // osgviewer's light model
        const auto* colourArray = dynamic_cast<const osg::Vec4Array*>(geometry.getColorArray());
        osg::Vec4 overall(1.0f, 1.0f, 1.0f, 1.0f);
        if (colourArray && !colourArray->empty() && followsVertexColour(state))
        {
            if (colourArray->getBinding() == osg::Array::BIND_PER_VERTEX &&
                (state.imageFile.empty() || !uvMapped))
            {
                std::map<osg::Vec4, unsigned> index;
                for (const osg::Vec4& c : *colourArray)
                {
                    const auto [at, added] =
                        index.emplace(c, static_cast<unsigned>(colours.textures.size()));
                    if (added)
                    {
                        colours.textures.push_back(
                            fixedFunctionTextureText(state, c, sceneAmbient, false));
                    }
                    colours.ofVertex.push_back(at->second);
                }
                const std::size_t vertices = vertexPositions(geometry).size();
                colours.ofVertex.resize(vertices,
                                        colours.ofVertex.empty() ? 0 : colours.ofVertex.back());
                colourKey = fixedFunctionTextureText(state, osg::Vec4(), sceneAmbient, false);
                return {};
            }
            overall = colourArray->front();
        }
        if (!state.imageFile.empty() && !uvMapped)
        {
            _context.warnings.add("textures on geometry without texture coordinates (left out)");
        }
        return "\n  " + fixedFunctionTextureText(state, overall, sceneAmbient, uvMapped);
    }

    const osg::Node& _root;
    const WriteOptions& _options;
    ExportContext _context;
    GraphCollector _graph;
    std::vector<std::pair<std::string, osg::ref_ptr<osg::Image>>> _images;
    std::string _textureDeclarations; ///< layered textures that a checker's cell names
    unsigned _declaredTextures = 0;
    bool _povGraph = false;
    osg::Matrixd _view;
    osg::Matrixd _projection;
    osg::Matrixd _toPov;
};

} // namespace

SceneText exportScene(const osg::Node& root, const WriteOptions& options,
                      const std::string& geometryInclude, const std::string& imageBase)
{
    SceneWriter writer(root, options, imageBase);
    return writer.write(geometryInclude);
}

} // namespace osgPov::writer
