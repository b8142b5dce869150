#version 120
// osgShadowExt caster stage: the light's camera sees the scene; the fragment stage stores the
// distance to the light sample (the eye of this camera).
#pragma import_defines(POV_IMPOSTOR_SPHERE, POV_VERTEX_W, POV_PATTERN)

#ifdef POV_VERTEX_W
attribute float povVertexW; // infinite planes: w = 0 vertices (see pov_surface.vert)
#endif

#ifdef POV_IMPOSTOR_SPHERE
attribute vec4 povSphere; // a sphere's box (pov_impostor.glsl, pov_surface.vert)
varying vec4 povImpostorEye;
varying vec4 povImpostorSphere;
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
#ifdef POV_IMPOSTOR_SPHERE
    povImpostorEye = povCasterEye;
    povImpostorSphere = povSphere;
#endif
#ifdef POV_PATTERN
    povPatternPosition = povPatternMatrix * vertex;
#endif
}
