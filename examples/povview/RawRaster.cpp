// SPDX-License-Identifier: MIT
#include "RawRaster.h"

#include <osgPovMaterial/MaterialLibrary>

#include <osg/Program>
#include <osg/StateSet>

namespace osgPov::povview
{

namespace
{

// The surface program's vertex transform (infinite planes' w included), nothing else.
const char* rawVertexShader = R"(#version 120
#pragma import_defines(POV_VERTEX_W, POV_IMPOSTOR_SPHERE)
#ifdef POV_VERTEX_W
attribute float povVertexW;
#endif
#ifdef POV_IMPOSTOR_SPHERE
attribute vec4 povSphere;
varying vec4 povImpostorEye;
varying vec4 povImpostorSphere;
bool povImpostorFarFace(vec3 vertex, vec3 faceNormal, vec4 sphere);
#endif
void main()
{
#ifdef POV_VERTEX_W
    gl_Position = gl_ModelViewProjectionMatrix * vec4(gl_Vertex.xyz, povVertexW);
#else
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
#endif
#ifdef POV_IMPOSTOR_SPHERE
    povImpostorEye = gl_ModelViewMatrix * gl_Vertex;
    povImpostorSphere = povSphere;
    if (povImpostorFarFace(gl_Vertex.xyz, gl_Normal, povSphere))
        gl_Position = vec4(0.0, 0.0, 2.0, 1.0);
#endif
}
)";

// A sphere's box finds its sphere, as visibility needs: the ray cast and the depth written.
const char* rawFragmentShader = R"(#version 120
#pragma import_defines(POV_IMPOSTOR_SPHERE)
#ifdef POV_IMPOSTOR_SPHERE
bool povImpostorHit(bool orthographic, float forward, bool bothSides, out vec3 point,
                    out vec3 normal, out vec4 eyePoint);
#endif
void main()
{
#ifdef POV_IMPOSTOR_SPHERE
    vec3 point, normal;
    vec4 eyePoint;
    if (!povImpostorHit(gl_ProjectionMatrix[3][3] == 1.0,
                        gl_ProjectionMatrix[2][2] > 0.0 ? 1.0 : -1.0, false, point, normal,
                        eyePoint))
        discard;
    vec4 clip = gl_ProjectionMatrix * eyePoint;
    gl_FragDepth =
        0.5 * (gl_DepthRange.diff * clip.z / clip.w + gl_DepthRange.near + gl_DepthRange.far);
#endif
    gl_FragColor = vec4(1.0);
}
)";

} // namespace

void useRawRasterProgram(osg::Node& root)
{
    osg::ref_ptr<osg::Program> program = new osg::Program;
    program->setName("osgPov raw raster");
    program->addShader(new osg::Shader(osg::Shader::VERTEX, rawVertexShader));
    program->addShader(new osg::Shader(osg::Shader::FRAGMENT, rawFragmentShader));
    program->addShader(osgPovMaterial::MaterialLibrary::createImpostorShader(osg::Shader::VERTEX));
    program->addShader(
        osgPovMaterial::MaterialLibrary::createImpostorShader(osg::Shader::FRAGMENT));
    program->addBindAttribLocation("povVertexW", osgPovMaterial::MaterialLibrary::vertexWAttribute);
    program->addBindAttribLocation("povSphere", osgPovMaterial::MaterialLibrary::sphereAttribute);
    root.getOrCreateStateSet()->setAttributeAndModes(
        program.get(),
        osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE | osg::StateAttribute::PROTECTED);
}

} // namespace osgPov::povview
