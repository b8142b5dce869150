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
vec4 povImpostorClipPosition(vec4 clipPosition, vec3 vertex, vec3 faceNormal, vec4 sphere);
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
    gl_Position = povImpostorClipPosition(gl_Position, gl_Vertex.xyz, gl_Normal, povSphere);
#endif
}
)";

// A sphere's box finds its sphere, as visibility needs: the ray cast and the depth written.
const char* rawFragmentShader = R"(#version 120
#pragma import_defines(POV_IMPOSTOR_SPHERE)
#ifdef POV_IMPOSTOR_SPHERE
bool povImpostorCameraHit(bool bothSides, out vec3 point, out vec3 normal, out vec4 eyePoint,
                          out float depth);
#endif
void main()
{
#ifdef POV_IMPOSTOR_SPHERE
    vec3 point, normal;
    vec4 eyePoint;
    float depth;
    if (!povImpostorCameraHit(false, point, normal, eyePoint, depth))
        discard;
    gl_FragDepth = depth;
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
