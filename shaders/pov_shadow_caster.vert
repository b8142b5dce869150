#version 120
// osgShadowExt caster stage: the light's camera sees the scene; the fragment stage stores the
// distance to the light sample (the eye of this camera).
#pragma import_defines(POV_VERTEX_W, POV_PATTERN)

#ifdef POV_VERTEX_W
attribute float povVertexW; // infinite planes: w = 0 vertices (see pov_surface.vert)
#endif

// Homogeneous: divided per fragment, exact for points at infinity.
varying vec4 povCasterEye;

#ifdef POV_PATTERN
// Transparent casters filter by their pattern's colour where the light crosses them.
uniform mat4 povPatternMatrix;
varying vec4 povPatternPosition;
#endif

void main()
{
#ifdef POV_VERTEX_W
    vec4 vertex = vec4(gl_Vertex.xyz, povVertexW);
#else
    vec4 vertex = gl_Vertex;
#endif
    povCasterEye = gl_ModelViewMatrix * vertex;
    gl_Position = gl_ProjectionMatrix * povCasterEye;
#ifdef POV_PATTERN
    povPatternPosition = povPatternMatrix * vertex;
#endif
}
