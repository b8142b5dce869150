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
#pragma import_defines(POV_VERTEX_W)
#ifdef POV_VERTEX_W
attribute float povVertexW;
#endif
void main()
{
#ifdef POV_VERTEX_W
    gl_Position = gl_ModelViewProjectionMatrix * vec4(gl_Vertex.xyz, povVertexW);
#else
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
#endif
}
)";

const char* rawFragmentShader = R"(#version 120
void main()
{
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
    program->addBindAttribLocation("povVertexW", osgPovMaterial::MaterialLibrary::vertexWAttribute);
    root.getOrCreateStateSet()->setAttributeAndModes(
        program.get(),
        osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE | osg::StateAttribute::PROTECTED);
}

} // namespace osgPov::povview
