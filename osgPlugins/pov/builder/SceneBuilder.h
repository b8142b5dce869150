// SPDX-License-Identifier: MIT
#pragma once

#include "CameraMatrices.h"
#include "CsgMesh.h"
#include "ProjectionRays.h"
#include "ShapeGeometry.h"
#include "scene/Diagnostics.h"
#include "scene/Scene.h"

#include <osgPovMaterial/CubeMirror>
#include <osgPovMaterial/RadiosityGather>

#include "scene/ImageMap.h"
#include "scene/Interior.h"
#include "scene/MeshCameraRays.h"
#include <osgPovMaterial/MaterialLibrary>
#include <osgPovMaterial/PlanarMirror>
#include <osgPovMaterial/ProjectionCube>
#include <osgShadowExt/ShadowLight>
#include <osgShadowExt/ShadowSettings>

#include <osg/ClearNode>
#include <osg/ref_ptr>

#include <chrono>
#include <functional>
#include <deque>
#include <map>
#include <set>
#include <tuple>
#include <string>
#include <vector>

namespace osgPov::builder
{

/// Options of the scene model → OSG step.
struct BuildOptions
{
    /// Leaves get fewer segments where they are small on screen (tessellationFor); false
    /// gives every curve tessellation.sphereSegments.
    bool screenSizedTessellation = true;
    /// Shadows of every light that is not shadowless (osgShadowExt); false draws none.
    bool shadows = true;
    /// Render the shadow maps and cube mirrors every frame, as for an animated scene
    /// (ShadowSettings::setStaticScene, CubeMirror::setDynamic).
    bool shadowsEveryFrame = false;
    /// The largest shadow map edge in texels (ShadowSettings::setMapSize).
    unsigned shadowMapSize = 2048;
    /// Area lights up to this many samples get one map per sample (ShadowSettings).
    unsigned maxAreaSamples = 64;
    /// Radiosity gathers at up to this many probes (1 to 8), as the scene's triangles allow.
    int radiosityProbes = 8;
    /// Larger ones: one map, filtered (true), or a coarser grid of maps (false).
    bool filteredLargeAreas = false;
    Tessellation tessellation;
    /// Spheres drawn as ray-cast impostors (a box whose fragments find the true sphere): exact
    /// silhouettes, depth and normals, as fast as a mesh (impostorbench). false tessellates
    /// them as every other curved shape. Spheres in intersections, differences and clipped
    /// objects, and those wearing texture layers or texture maps are tessellated either way.
    bool sphereImpostors = true;
    /// With screen-sized tessellation: how far, in pixels at the render size, a tessellated
    /// silhouette may lie inside the true curve (the quality knob; fewer triangles when larger).
    double tessellationTolerancePixels = 0.01;
    /// The viewport POV-Ray's camera is matched to (only its shape matters, see CameraMatrices).
    int imageWidth = 320;
    int imageHeight = 240;
    /// The CSG booleans of one build stop after this long (the rest is drawn approximately,
    /// with a warning): an upper bound on the build time of any scene.
    double csgSeconds = 30.0;
    /// Write working colour values as they are, neither clamped nor encoded (SceneShading).
    bool rawOutput = false;
    /// Cameras that form no plane image (fisheye, panoramic, ...): the cube texels across the
    /// angle between neighbouring pixels' rays (ProjectionRays), the quality knob.
    double projectionTexelsPerPixel = 2.0;
    /// Media: steps of each pixel's march through a container (the quality knob; the
    /// integral's error falls as 1 / steps).
    int mediaSteps = 64;
};

/// What a build produces: the graph, which carries its own programs, uniforms, lights and
/// clear colour (so stock viewers show it shaded), and the exact POV-Ray camera.
struct BuildResult
{
    /// The root clears to the scene's background and holds the scene StateSet.
    osg::ref_ptr<osg::ClearNode> root;
    /// Where the objects are: the root, or the ShadowedScene under it when lights cast shadows.
    osg::Group* objects = nullptr;
    CameraMatrices camera;
    unsigned triangles = 0;
    unsigned lights = 0;
};

/// scene::Scene → OSG graph. Subclass and override a create* hook to change one step.
class SceneBuilder
{
public:
    explicit SceneBuilder(const BuildOptions& options, scene::DiagnosticSink& diagnostics);
    virtual ~SceneBuilder() = default;

    BuildResult build(const scene::Scene& scene);

protected:
    /// One object and what it contains; nullptr when nothing of it is drawn. `inherited` is
    /// the texture of the CSG it is part of, for children without one.
    virtual osg::ref_ptr<osg::Node> createObject(const scene::Object& object,
                                                 const scene::Texture* inherited);
    /// Union and an opaque merge: a group of the children (a merge's inner surfaces do not
    /// show where nothing is seen through).
    virtual osg::ref_ptr<osg::Node> createGroup(const scene::Object& object, const scene::Csg& csg,
                                                const scene::Texture& texture);
    /// Intersection and difference: exact mesh booleans (CsgMesh), a drawable per child.
    virtual osg::ref_ptr<osg::Node> createSolidCsg(const scene::Object& object,
                                                   const scene::Texture& texture);
    /// Any CSG with clipped_by, and a merge seen through: its leaves' surfaces classified
    /// (CsgClassify), cut to the clipping objects, a merge's inner surfaces left out.
    osg::ref_ptr<osg::Node> createClassifiedCsg(const scene::Object& object, const scene::Csg& csg,
                                                const scene::Texture& texture);
    /// The kept parts of a CSG's leaves, a drawable each, under one Geode.
    osg::ref_ptr<osg::Node> createCsgParts(const scene::Object& object,
                                           const std::vector<CsgPart>& parts);
    virtual osg::ref_ptr<osg::Node> createLeaf(const scene::Object& object,
                                               const scene::Texture& texture);
    /// quadric, cubic, quartic, poly, polynomial: the surface meshed where it is (PolynomialMesh).
    osg::ref_ptr<osg::Node> createPolynomial(const scene::Object& object,
                                             const scene::Polynomial& polynomial,
                                             const scene::Texture& texture);
    /// A leaf's drawable under a Geode with its material (what createLeaf does with its shape).
    osg::ref_ptr<osg::Node> createSurfaceNode(const scene::Object& object,
                                              osg::ref_ptr<osg::Geometry> geometry,
                                              const scene::Texture& texture);
    /// A sphere's ray-cast box (createSphereImpostorGeometry) where BuildOptions allow one for
    /// this object and texture; null where it is to be tessellated.
    osg::ref_ptr<osg::Geometry> impostorFor(const scene::Object& object,
                                            const scene::Texture& texture) const;
    /// Cuts a leaf's mesh (in its own coordinates) to its clipped_by objects.
    static void applyClip(const scene::Object& object, TriangleMesh& mesh);
    /// mesh and mesh2: one drawable per texture its faces wear.
    virtual osg::ref_ptr<osg::Node> createMesh(const scene::Object& object, const scene::Mesh& mesh,
                                               const scene::Texture& texture);
    /// The geometry of a sphere, box, plane ...; nullptr for a degenerate one.
    virtual osg::ref_ptr<osg::Geometry> createShape(const scene::Shape& shape,
                                                    const Tessellation& tessellation);
    /// The tessellation of a leaf object: as many segments as keep its silhouette within
    /// 0.01 pixel of the true curve through the scene's camera, up to
    /// tessellation.sphereSegments (an object far away or small needs far fewer).
    Tessellation tessellationFor(const scene::Object& object) const;
    /// How many pixels of the image one scene unit covers at a sphere (centre, radius) the
    /// camera sees whole; none for a wide projection or a sphere around or behind the eye.
    std::optional<double> pixelsPerUnitAt(const glm::dvec3& centre, double radius) const;
    /// Whether the camera's rays form a plane image a projection matrix draws: a perspective
    /// or orthographic camera whose lens `normal` (if any) cannot be drawn otherwise.
    bool drawsPlaneImage() const;
    /// Whether a plane can be seen beyond POV-Ray's 10^7 ray length at some pixel centre (true
    /// for anything that is not a plane seen through a perspective camera).
    bool needsRayLengthCut(const scene::Object& object) const;
    /// `textureToGeometry` maps the space of the object wearing the texture (the one its
    /// patterns are relative to) to the geometry's coordinates (a CSG's, for its parts).
    virtual osgPovMaterial::MaterialParams
    createMaterial(const scene::Object& object, const scene::Texture& texture,
                   const glm::dmat4& textureToGeometry = glm::dmat4(1.0));
    /// The sky_sphere drawn where no surface is, over `background` (working values, composed
    /// over black); null when it has nothing to draw.
    virtual osg::ref_ptr<osg::Node> createSky(const scene::SkySphere& sky,
                                              const glm::dvec3& background, int version);
    /// A PlanarMirror for each reflecting plane (up to maxMirrors; planes inside unions without
    /// bounds too), their textures in _mirrors for the planes' materials and nodes.
    std::vector<osg::ref_ptr<osgPovMaterial::PlanarMirror>>
    createMirrors(const scene::Scene& scene);
    /// A reflecting plane in world space as (unit normal, d), n·p = d, its normal towards the
    /// eye: the reflection shows the eye's side.
    glm::dvec4 mirrorPlane(const scene::Object& object, const scene::Plane& plane) const;
    /// A CubeMirror for each other reflecting object of finite size (up to maxCubeMirrors),
    /// centred on it, and, for a projection that forms no plane image, for each reflecting
    /// plane, seen from the eye's mirror image; in _cubeMirrors for its own and its CSG
    /// children's materials. A refracting object gets its inside cube too; so does each
    /// refracting child of a top-level union (through unions), with its own surroundings.
    std::vector<osg::ref_ptr<osgPovMaterial::CubeMirror>>
    createCubeMirrors(const scene::Scene& scene);
    /// Whether `object`, wearing `texture`, bends the rays through it: an interior with an
    /// ior, a pigment that shows through, and a shape other than a torus.
    bool refracts(const scene::Object& object, const scene::Texture& texture) const;
    /// The scene's radiosity (global_settings { radiosity {...} }): a RadiosityGather at
    /// radiosityCentre() whose passes `showScene` fills, bound on the root for every surface.
    void addRadiosity(const scene::Scene& scene, BuildResult& result,
                      const std::function<void(osg::Camera&)>& showScene);
    /// Whether the camera lies inside a solid that is not hollow: POV-Ray then draws neither
    /// fog nor media.
    bool cameraInsideSolid(const scene::Scene& scene) const;
    /// What the scene's atmospheric media of one density throughout take out of the light per
    /// unit of length, for lights with media_attenuation (zero where the camera's rays see no
    /// media); patterned ones are left out, with a warning.
    glm::dvec3 constantAtmosphereExtinction(const scene::Scene& scene,
                                            const std::vector<scene::Media>& atmosphere);
    /// The scene's fogs in the node kit's terms; none where POV-Ray would draw none.
    std::vector<osgPovMaterial::FogParams> createFogs(const scene::Scene& scene);
    /// `pattern` as `object`'s surface here can read it: a uv-mapped one where the geometry has
    /// no uv coordinates (every shape but a mesh, and any normal) reads the points, with a
    /// warning where povray would read uv coordinates. `what`: "pigment", "normal", ...
    scene::PigmentPattern readableOn(const scene::Object& object,
                                     const scene::PigmentPattern& pattern, const char* what);
    /// A pigment pattern in the node kit's terms.
    /// `withColours` false: a normal's pattern, whose value alone is read.
    osgPovMaterial::PatternParams createPattern(const scene::PigmentPattern& pattern,
                                                const glm::dmat4& textureToGeometry,
                                                const scene::SourceLoc& loc,
                                                bool withColours = true);
    /// A normal's pattern in the node kit's terms, its normal map's entries (one level) among
    /// them; `pattern` already readable on the surface (readableOn).
    osgPovMaterial::NormalParams createNormal(const scene::NormalPattern& normal,
                                              const scene::PigmentPattern& pattern,
                                              const glm::dmat4& textureToGeometry,
                                              const scene::SourceLoc& loc);
    /// The GLSL of a function or pigment_pattern and the patterns it reads into `p` (kind
    /// Function); false (and a warning) when a function has none here: not compiled, or with
    /// a part of no GLSL form.
    bool functionPattern(osgPovMaterial::PatternParams& p, const scene::Pattern& shape,
                         bool pigment, const scene::SourceLoc& loc);
    /// A warp in the node kit's terms.
    static osgPovMaterial::WarpParams createWarp(const scene::Warp& w);
    /// An image map's picture as a texture, one per picture and wrap mode; with `indices`, a
    /// palette picture's index in each colour channel (a bump map's heights). A pigment's
    /// (`entries`) holds its palette entries' transmit in alpha and, when some entry has a
    /// filter, the filters in a second half of rows (PatternParams::imageFilterRows).
    osg::ref_ptr<osg::Texture2D> imageTexture(const scene::ImageMap& map, bool indices,
                                              bool entries);
    std::map<std::tuple<const scene::RasterImage*, bool, bool, const scene::ImageMap*>,
             osg::ref_ptr<osg::Texture2D>>
        _imageTextures;
    /// Pictures the builder makes (a material_map's entries), alive as long as the cache that
    /// knows them by their address.
    std::vector<std::shared_ptr<const scene::RasterImage>> _madePictures;
    virtual osgPovMaterial::LightParams createLight(const scene::LightSource& light);
    /// Adds the geometry to the geode with its material and shadow role (transparent
    /// materials filter the light instead of blocking it), and one more drawable sharing its
    /// vertices for each texture layer above the topmost opaque one.
    /// A checker of textures draws each entry through addSurface in its own cells; a texture
    /// map (addTextureMap) each entry where it weighs, over the entries drawn before it.
    struct SelectedCell
    {
        osg::Matrixf toPattern; ///< the geometry's coordinates → the checker's pattern space
        int cell = -1;          ///< 0 or 1; −1: a texture map's entry
        osgPovMaterial::PatternParams map;  ///< MaterialParams::selectMap
        osgPovMaterial::PatternParams gate; ///< MaterialParams::selectGate
        float weight = -1.0f;               ///< MaterialParams::selectWeight
        int layer = 0;                      ///< drawn over the entries before it (> 0)
    };
    void addSurface(osg::Geode& geode, osg::Geometry& geometry, const scene::Object& object,
                    const scene::Texture& texture,
                    const glm::dmat4& textureToGeometry = glm::dmat4(1.0),
                    const SelectedCell* cell = nullptr);
    /// `texture { PATTERN texture_map {...} }`, a list pattern of textures, or `average`: each
    /// run of equal entries is the same vertices drawn again where it weighs.
    void addTextureMap(osg::Geode& geode, osg::Geometry& geometry, const scene::Object& object,
                       const scene::Texture& texture, const glm::dmat4& textureToGeometry,
                       const SelectedCell* cell);
    /// One entry of a map of textures, drawn where `entry` selects: on the geometry itself for
    /// the `first` drawn, else on a copy sharing its vertices, which casts no shadow (the
    /// first does for the whole surface).
    void addEntrySurface(osg::Geode& geode, osg::Geometry& geometry, bool first,
                         const scene::Object& object, const scene::Texture& texture,
                         const glm::dmat4& textureToGeometry, const SelectedCell& entry);
    /// `texture { material_map { "file" TEXTURE... } }`: each texture a pixel picks is the same
    /// vertices drawn again where its pixels lie (a picture of them, read as an image map).
    void addMaterialMap(osg::Geode& geode, osg::Geometry& geometry, const scene::Object& object,
                        const scene::Texture& texture, const glm::dmat4& textureToGeometry,
                        const SelectedCell* cell);
    /// What osgShadowExt needs of a light to give it shadows (Kind::None for shadowless).
    virtual osgShadowExt::ShadowLight createShadowLight(const scene::LightSource& light);
    /// The ShadowedScene the objects go under when any light casts shadows; null otherwise.
    osg::ref_ptr<osg::Group> createShadowedScene(const scene::Scene& scene);

    /// Warns once per feature the renderer does not show yet, at the first place it is used.
    void warnNotRendered(const std::string& feature, const scene::SourceLoc& loc);
    /// One warning per keyword of an untyped part of a texture or object (`modifiersOnly`: the
    /// entries of an unrendered shape that would matter to typed shapes, too).
    void warnUntyped(const scene::GenericItemRef& untyped, bool modifiersOnly = false);
    /// What an object's interior has that is not drawn (media, dispersion, refraction without
    /// a cube mirror, fade without refraction).
    void warnInterior(const scene::Object& object);
    /// The media volumes of `object` and, in a union, of its children (MediaVolumes.cpp):
    /// each drawn object goes into _mediaDrawn. Returns whether all of its media (none
    /// counts) are drawn. `inherited`: a union's interior, which its
    /// children without their own wear; `shadowed`: under the ShadowAtlas, whose shadows the
    /// scattered light gets.
    bool collectMedia(const scene::Object& object, const glm::dmat4& parentToWorld,
                      const std::optional<scene::Interior>& inherited,
                      const std::vector<scene::LightSource>& lights, bool shadowed,
                      std::vector<osg::ref_ptr<osg::Node>>& out);
    /// POV-Ray's atmospheric media (`media {...}` statements): every ray, up to 10^7 units.
    osg::ref_ptr<osg::Node> createAtmosphere(const std::vector<scene::Media>& media,
                                             const std::vector<scene::LightSource>& lights,
                                             bool shadowed, const scene::SourceLoc& loc);
    /// The media in `volume`'s container: null where none acts.
    osg::ref_ptr<osg::Node> createMediaNode(osgPovMaterial::MediaVolumeParams& volume,
                                            const std::vector<scene::Media>& media,
                                            const std::vector<scene::LightSource>& lights,
                                            bool shadowed, const scene::SourceLoc& loc);
    /// A pigment's or normal's (`block`) untyped part: its untyped pattern's word once, or a
    /// typed pattern's untyped modifiers (warp, slope_map ...) one by one.
    void warnUntypedPattern(const char* block, bool typed, const scene::GenericItemRef& unrendered);

private:
    CameraMatrices createCamera(const scene::Scene& scene, const osg::Node& root);
    /// A projection that forms no plane image (scene::isPlanarProjection false): the `viewed`
    /// nodes move from the root into a ProjectionCube's faces, and the root draws its screen.
    void projectThroughCube(BuildResult& result, const std::vector<osg::ref_ptr<osg::Node>>& viewed,
                            const scene::SourceLoc& loc);
    /// One ProjectionCube around `eye` drawing `rays`, its faces showing the `viewed` nodes.
    void addProjectionCube(BuildResult& result, const std::vector<osg::ref_ptr<osg::Node>>& viewed,
                           const glm::dvec3& eye, const ProjectionRays& rays);
    /// mesh_camera (builder/MeshCameraView.cpp): a perspective or orthographic camera in
    /// disguise becomes that camera (drawn exactly); any other is drawn through cubes around
    /// the point its rays meet, one per side-by-side camera of distribution 2.
    void resolveMeshCamera(const scene::Scene& scene);
    /// The distance from `eye` to the nearest object not around it (infinity when none).
    static double nearestObjectFrom(const scene::Scene& scene, const glm::dvec3& eye);
    void projectMeshCamera(BuildResult& result, const std::vector<osg::ref_ptr<osg::Node>>& viewed,
                           const scene::SourceLoc& loc);

    /// A built CSG (null when nothing of it is drawn), for the instances that share its
    /// children and texture.
    struct SharedCsg
    {
        const void* children;
        scene::Texture texture;
        osg::ref_ptr<osg::Node> node;
    };
    std::vector<SharedCsg> _csgs;
    bool _shadows = false;
    scene::CameraRays _rays;
    /// The mesh camera's rays, when they are drawn through cubes (_rays.type Mesh).
    std::shared_ptr<const scene::MeshCameraRays> _meshRays;
    /// How far the nearest object is from where the mesh camera's rays meet.
    double _meshNearest = 0.0;
    /// The shadow maps' settings, whose view edge the projection cubes raise.
    osg::ref_ptr<osgShadowExt::ShadowSettings> _shadowSettings;
    /// global_settings' noise_generator, for patterns that name none.
    scene::NoiseGenerator _noiseGenerator = scene::NoiseGenerator::RangeCorrected;
    glm::dvec3 _iridWavelength{0.70, 0.52, 0.48}; ///< global_settings irid_wavelength
    int _waveCount = 10;                          ///< global_settings' number_of_waves
    bool _anyTransparent = false;
    /// Each mirror pass draws the whole scene again: a bound on the cost.
    static constexpr std::size_t maxMirrors = 2;
    /// During build(): each reflecting plane's mirror (owned by the mirrors build() keeps).
    std::map<const scene::Object*, osgPovMaterial::PlanarMirror*> _mirrors;
    /// Each cube mirror renders the scene six times (once for a static scene).
    static constexpr std::size_t maxCubeMirrors = 32;
    int _maxTraceLevel = 5;
    /// A 3.7 scene with radiosity: materials get no ambient (the gather replaces it).
    bool _radiosityReplacesAmbient = false;
    /// During build(): the cube mirror of each reflecting object and of its CSG children.
    std::map<const scene::Object*, osgPovMaterial::CubeMirror*> _cubeMirrors;
    /// During build(): a refracting object's own cube, for it and its CSG children;
    /// `_insideCubeOwners` keeps which top-level object each cube shows.
    std::map<const scene::Object*, osgPovMaterial::CubeMirror*> _insideCubes;
    /// The objects whose media are drawn (collectMedia).
    std::set<const scene::Object*> _mediaDrawn;
    /// The containers whose media dim shadow rays (collectMedia), with where each was written.
    std::vector<std::pair<osgPovMaterial::MediaShadowParams, scene::SourceLoc>> _mediaShadows;
    /// What the media take out of a ray per unit of length, each density its mean over
    /// `points` (the container's own coordinates; `patterned` where one varies).
    glm::dvec3 meanExtinction(const std::vector<scene::Media>& media,
                              const std::vector<glm::dvec3>& points, bool& patterned) const;
    /// Whether the camera lies inside a solid that is not hollow (cameraInsideSolid), once per
    /// build: then neither fog nor media are drawn.
    bool _cameraInSolid = false;
    /// The side the materials being made draw (MaterialParams::drawSide): 1 the outside, −1 the
    /// inside (an interior_texture's copy), 0 both.
    float _drawSide = 0.0f;
    /// The inside copies of objects with an interior_texture, kept while the graph is built.
    std::deque<scene::Object> _insideCopies;
    /// During build(): every object's interior (CSG children wear their parent's, unless they
    /// have their own).
    std::map<const scene::Object*, scene::Interior> _objectInteriors;
    std::vector<std::pair<const scene::Object*, osg::ref_ptr<osgPovMaterial::CubeMirror>>>
        _insideCubeOwners;
    /// During build(): the refracting children of top-level unions that have cubes of their
    /// own, and the nodes createObject made for them (their cubes hide or show them).
    /// Each with its parent's world transform.
    std::map<const scene::Object*, scene::Transform> _cubeChildren;
    std::map<const scene::Object*, osg::ref_ptr<osg::Node>> _cubeChildNodes;
    /// `node`, remembered when `object` is one of _cubeChildren.
    osg::ref_ptr<osg::Node> rememberCubeChild(const scene::Object& object,
                                              osg::ref_ptr<osg::Node> node);
    /// Built meshes, keyed by their MeshData: `object { Declared }` copies share them.
    std::vector<SharedCsg> _meshes;
    std::chrono::steady_clock::time_point _csgDeadline;

    BuildOptions _options;
    scene::DiagnosticSink& _diagnostics;
    osg::ref_ptr<osgPovMaterial::MaterialLibrary> _materials;
    std::set<std::string> _warned;
    unsigned _triangles = 0;
};

} // namespace osgPov::builder
