// SPDX-License-Identifier: MIT
// Spheres as meshes or as ray-cast impostors (geometry #4: "measure both and keep what wins on
// error per millisecond"). A grid of N × N spheres is drawn both ways, headless, and each
// image is compared with the exact one (the same camera's rays against the true spheres,
// traced here on the CPU): the share of pixels whose coverage differs, the mean shading error
// where both cover, and the median frame time.
//   usage: impostorbench [WIDTH HEIGHT]
#include "OffscreenRenderer.h"

#include <osg/CullFace>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Program>
#include <osg/Shader>
#include <osg/Uniform>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace
{

const osg::Vec3d lightDirection =
    osg::Vec3d(-0.4, 0.7, -0.6) / osg::Vec3d(-0.4, 0.7, -0.6).length();

struct Sphere
{
    osg::Vec3d centre;
    double radius;
};

/// The shading both ways and the reference share: 0.2 + 0.8 Lambert, never black.
double shade(const osg::Vec3d& normal)
{
    return 0.2 + 0.8 * std::max(0.0, normal * lightDirection);
}

const char* meshVertex = R"(#version 120
varying vec3 normal;
void main() { normal = gl_Normal; gl_Position = ftransform(); }
)";

const char* meshFragment = R"(#version 120
uniform vec3 light;
varying vec3 normal;
void main() {
    float v = 0.2 + 0.8 * max(dot(normalize(normal), light), 0.0);
    gl_FragColor = vec4(vec3(v), 1.0);
}
)";

// Each box vertex carries its sphere (centre, radius) in texture coordinate 0.
const char* impostorVertex = R"(#version 120
varying vec3 position;
varying vec4 sphere;
void main() { position = gl_Vertex.xyz; sphere = gl_MultiTexCoord0; gl_Position = ftransform(); }
)";

const char* impostorFragment = R"(#version 120
uniform vec3 light;
uniform vec3 eye;
varying vec3 position;
varying vec4 sphere;
void main() {
    vec3 d = normalize(position - eye);
    vec3 oc = eye - sphere.xyz;
    float b = dot(oc, d);
    // r² less the squared distance from the centre to the ray: no cancellation of two large
    // numbers where the sphere is far and small.
    vec3 h = oc - b * d;
    float disc = sphere.w * sphere.w - dot(h, h);
    if (disc < 0.0) discard;
    vec3 p = eye + (-b - sqrt(disc)) * d;
    vec3 n = (p - sphere.xyz) / sphere.w;
    vec4 clip = gl_ModelViewProjectionMatrix * vec4(p, 1.0);
    gl_FragDepth = 0.5 * clip.z / clip.w + 0.5;
    float v = 0.2 + 0.8 * max(dot(n, light), 0.0);
    gl_FragColor = vec4(vec3(v), 1.0);
}
)";

osg::ref_ptr<osg::Geometry> meshSpheres(const std::vector<Sphere>& spheres, int segments)
{
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array;
    osg::ref_ptr<osg::DrawElementsUInt> triangles = new osg::DrawElementsUInt(GL_TRIANGLES);
    const int rings = segments / 2;
    for (const Sphere& s : spheres)
    {
        const auto first = static_cast<unsigned>(vertices->size());
        for (int j = 0; j <= rings; ++j)
        {
            const double phi = M_PI * j / rings;
            for (int i = 0; i <= segments; ++i)
            {
                const double theta = 2.0 * M_PI * i / segments;
                const osg::Vec3d n(std::sin(phi) * std::cos(theta), std::cos(phi),
                                   std::sin(phi) * std::sin(theta));
                vertices->push_back(s.centre + n * s.radius);
                normals->push_back(n);
            }
        }
        for (int j = 0; j < rings; ++j)
        {
            for (int i = 0; i < segments; ++i)
            {
                const unsigned a = first + j * (segments + 1) + i;
                const unsigned b = a + segments + 1;
                for (const unsigned v : {a, a + 1, b, a + 1, b + 1, b})
                {
                    triangles->push_back(v);
                }
            }
        }
    }
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    g->setUseVertexBufferObjects(true);
    g->setUseDisplayList(false);
    g->setVertexArray(vertices.get());
    g->setNormalArray(normals.get(), osg::Array::BIND_PER_VERTEX);
    g->addPrimitiveSet(triangles.get());
    return g;
}

osg::ref_ptr<osg::Geometry> impostorBoxes(const std::vector<Sphere>& spheres)
{
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec4Array> ids = new osg::Vec4Array;
    osg::ref_ptr<osg::DrawElementsUInt> triangles = new osg::DrawElementsUInt(GL_TRIANGLES);
    // The cube's faces, each wound counter-clockwise seen from outside.
    const unsigned faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                  {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const Sphere& s : spheres)
    {
        const auto first = static_cast<unsigned>(vertices->size());
        for (int c = 0; c < 8; ++c)
        {
            const osg::Vec3d corner((c & 1) ? 1 : -1, (c & 2) ? 1 : -1, (c & 4) ? 1 : -1);
            vertices->push_back(s.centre + corner * s.radius);
            ids->push_back(osg::Vec4(s.centre, s.radius));
        }
        for (const auto& f : faces)
        {
            for (const unsigned v : {f[0], f[1], f[2], f[0], f[2], f[3]})
            {
                triangles->push_back(first + v);
            }
        }
    }
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    g->setUseVertexBufferObjects(true);
    g->setUseDisplayList(false);
    g->setVertexArray(vertices.get());
    g->setTexCoordArray(0, ids.get(), osg::Array::BIND_PER_VERTEX);
    g->addPrimitiveSet(triangles.get());
    return g;
}

osg::ref_ptr<osg::Node> withProgram(osg::Geometry* geometry, const char* vertex,
                                    const char* fragment, const osg::Vec3d& eye)
{
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(geometry);
    osg::StateSet* ss = geode->getOrCreateStateSet();
    osg::ref_ptr<osg::Program> program = new osg::Program;
    program->addShader(new osg::Shader(osg::Shader::VERTEX, vertex));
    program->addShader(new osg::Shader(osg::Shader::FRAGMENT, fragment));
    ss->setAttributeAndModes(program.get());
    ss->addUniform(new osg::Uniform("light", osg::Vec3f(lightDirection)));
    ss->addUniform(new osg::Uniform("eye", osg::Vec3f(eye)));
    ss->setAttributeAndModes(new osg::CullFace(osg::CullFace::BACK));
    return geode;
}

/// The exact image: each pixel centre's ray against the true spheres (GL row order).
std::vector<double> reference(const std::vector<Sphere>& spheres, const osg::Matrixd& view,
                              const osg::Matrixd& projection, int width, int height,
                              const osg::Vec3d& eye)
{
    const osg::Matrixd toWorld = osg::Matrixd::inverse(view * projection);
    std::vector<double> image(std::size_t(width) * height, -1.0);
    for (int y = 0; y < height; ++y)
    {
        for (int x = 0; x < width; ++x)
        {
            const double nx = 2.0 * (x + 0.5) / width - 1.0;
            const double ny = 2.0 * (y + 0.5) / height - 1.0;
            const osg::Vec3d far = osg::Vec3d(nx, ny, 1.0) * toWorld;
            osg::Vec3d d = far - eye;
            d.normalize();
            double best = HUGE_VAL;
            osg::Vec3d normal;
            for (const Sphere& s : spheres)
            {
                const osg::Vec3d oc = eye - s.centre;
                const double b = oc * d;
                const double disc = b * b - oc * oc + s.radius * s.radius;
                if (disc < 0.0)
                {
                    continue;
                }
                const double t = -b - std::sqrt(disc);
                if (t > 0.0 && t < best)
                {
                    best = t;
                    normal = (eye + d * t - s.centre) / s.radius;
                }
            }
            if (best < HUGE_VAL)
            {
                image[std::size_t(y) * width + x] = shade(normal);
            }
        }
    }
    return image;
}

struct Measured
{
    double coverage = 0.0; ///< share of pixels covered in one image only
    double shading = 0.0;  ///< mean |difference| in 8-bit levels where both cover
    double frameMs = 0.0;
};

Measured measure(const osgPov::headless::RenderOutput& out, const std::vector<double>& exact)
{
    Measured m;
    m.frameMs = out.medianFrameMs;
    const unsigned char* data = out.image->data();
    std::size_t differ = 0;
    std::size_t both = 0;
    double sum = 0.0;
    for (std::size_t i = 0; i < exact.size(); ++i)
    {
        // OSG clears to (0.2, 0.2, 0.4); the spheres are grey.
        const int value = data[3 * i];
        const bool covered = data[3 * i + 2] == value;
        const bool exactCovered = exact[i] >= 0.0;
        if (covered != exactCovered)
        {
            ++differ;
        }
        else if (covered)
        {
            ++both;
            sum += std::abs(value - 255.0 * exact[i]);
        }
    }
    m.coverage = double(differ) / double(exact.size());
    m.shading = both ? sum / double(both) : 0.0;
    return m;
}

} // namespace

int main(int argc, char** argv)
{
    const int width = argc > 2 ? std::atoi(argv[1]) : 640;
    const int height = argc > 2 ? std::atoi(argv[2]) : 480;
    osgPov::headless::applyRendererMallocSettings();
    std::printf("%-10s %-14s %12s %14s %12s %12s\n", "spheres", "drawn as", "triangles",
                "coverage err", "shading err", "frame ms");
    for (const int n : {1, 10, 100})
    {
        std::vector<Sphere> spheres;
        const double spacing = 2.5;
        for (int i = 0; i < n; ++i)
        {
            for (int j = 0; j < n; ++j)
            {
                spheres.push_back(
                    {osg::Vec3d((i - 0.5 * (n - 1)) * spacing, (j - 0.5 * (n - 1)) * spacing, 0.0),
                     1.0});
            }
        }
        // The grid fills the view: its half width at 45° from 1.3 of it away.
        const double half = 0.5 * n * spacing;
        const osg::Vec3d eye(0.3 * half, 0.2 * half, -2.6 * half);
        const osg::Matrixd view =
            osg::Matrixd::lookAt(eye, osg::Vec3d(0, 0, 0), osg::Vec3d(0, 1, 0));
        const osg::Matrixd projection =
            osg::Matrixd::perspective(45.0, double(width) / height, 0.5 * half, 6.0 * half);
        const std::vector<double> exact = reference(spheres, view, projection, width, height, eye);
        const auto run = [&](osg::ref_ptr<osg::Node> scene, const char* label, std::size_t tris)
        {
            osgPov::headless::RenderRequest request;
            request.scene = scene;
            request.view = view;
            request.projection = projection;
            request.width = width;
            request.height = height;
            request.frames = 10;
            const osgPov::headless::RenderOutput out = osgPov::headless::renderOffscreen(request);
            if (!out.image)
            {
                std::fprintf(stderr, "impostorbench: %s\n", out.error.c_str());
                std::exit(1);
            }
            const Measured m = measure(out, exact);
            std::printf("%-10d %-14s %12zu %13.4f%% %12.2f %12.2f\n", n * n, label, tris,
                        100.0 * m.coverage, m.shading, m.frameMs);
        };
        for (const int segments : {96, 48, 16})
        {
            char label[32];
            std::snprintf(label, sizeof label, "mesh %d", segments);
            run(withProgram(meshSpheres(spheres, segments).get(), meshVertex, meshFragment, eye),
                label, spheres.size() * std::size_t(segments) * segments);
        }
        run(withProgram(impostorBoxes(spheres).get(), impostorVertex, impostorFragment, eye),
            "impostor", spheres.size() * 12);
    }
    return 0;
}
