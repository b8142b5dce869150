#version 120
// osgPovMaterial surface vertex stage: hands the fragment stage POV-Ray world-space data.
// World space is recovered from OSG's view matrix uniforms, so any viewer and manipulator works.

#pragma import_defines(POV_IMPOSTOR_SPHERE, POV_VERTEX_W, POV_LIGHT_COUNT, POV_PATTERN, POV_NORMAL, POV_FOG_COUNT, POV_REFLECTION, POV_MIRROR, POV_TRANSPARENT, POV_SELECT, POV_UV_MAPPING, POV_RADIOSITY)

#ifndef POV_LIGHT_COUNT
#define POV_LIGHT_COUNT 0
#endif

uniform mat4 osg_ViewMatrix;
uniform mat4 osg_ViewMatrixInverse;

#ifdef POV_VERTEX_W
// Infinite planes: the w of each vertex (0 = a direction, a point at infinity) comes apart from
// the Vec3 positions, since OSG's intersectors and functors cannot read Vec4 vertex arrays.
attribute float povVertexW;
#endif

#ifdef POV_IMPOSTOR_SPHERE
// A box drawn for a sphere (pov_impostor.glsl): its centre and radius in every vertex.
attribute vec4 povSphere;
varying vec4 povImpostorEye;
varying vec4 povImpostorSphere;
vec4 povImpostorClipPosition(vec4 clipPosition, vec3 vertex, vec3 faceNormal, vec4 sphere);
#endif

// Homogeneous: infinite planes have vertices at infinity (w = 0); the fragment stage divides.
varying vec4 povWorldPosition;
varying vec3 povWorldNormal;

#if defined(POV_REFLECTION) && !defined(POV_MIRROR)
// Where the pixel lies on the screen: a planar mirror reads its reflection there.
varying vec4 povScreenPosition;
#endif

#ifdef POV_SELECT
// A checker of textures' space (pov_surface.frag draws one cell).
uniform mat4 povSelectMatrix;
varying vec4 povSelectPosition;
#endif

#ifdef POV_NORMAL
// The normal pattern's space, and the geometry's own normal (pov_normal.frag).
uniform mat4 povNPatternMatrix;
varying vec4 povNPatternPosition;
varying vec3 povLocalNormal;
#endif

#ifdef POV_PATTERN
// The pigment's pattern space, from the geometry's own coordinates (pov_pattern.frag).
uniform mat4 povPatternMatrix;
varying vec4 povPatternPosition;
#elif POV_LIGHT_COUNT == 0 && !defined(POV_FOG_COUNT) && !defined(POV_TRANSPARENT) && !defined(POV_RADIOSITY)
// Without lights (fog, anything showing through, or gathered light) a solid pigment gives a
// surface one colour (ambient and emission): computed and encoded here, once per vertex,
// instead of once per pixel (pov_common.glsl).
#define POV_FLAT_COLOR
uniform vec3 povPigment;
uniform vec2 povFilterTransmit;
varying vec3 povFlatColor;
vec3 povEncodeOutput(vec3 c);
float povOpacity(vec3 pigment, vec2 ft);
vec3 povAmbientColor(vec3 pigment, float opacity);
#endif

void main()
{
#ifdef POV_VERTEX_W
    vec4 vertex = vec4(gl_Vertex.xyz, povVertexW);
#else
    vec4 vertex = gl_Vertex;
#endif
    vec4 eyePosition = gl_ModelViewMatrix * vertex;
    povWorldPosition = osg_ViewMatrixInverse * eyePosition;
    // The inverse transpose of (viewInverse · modelView) is transpose(view) · gl_NormalMatrix;
    // "v * M" is transpose(M) · v. Exact even when the view matrix is not orthonormal.
    povWorldNormal = (vec4(gl_NormalMatrix * gl_Normal, 0.0) * osg_ViewMatrix).xyz;
    gl_Position = gl_ProjectionMatrix * eyePosition;
#ifdef POV_IMPOSTOR_SPHERE
    povImpostorEye = eyePosition;
    povImpostorSphere = povSphere;
#ifndef POV_TRANSPARENT
    // An opaque sphere needs only the near faces of its box (pov_impostor.glsl).
    gl_Position = povImpostorClipPosition(gl_Position, vertex.xyz, gl_Normal, povSphere);
#endif
#endif
#if defined(POV_REFLECTION) && !defined(POV_MIRROR)
    povScreenPosition = gl_Position;
#endif
#if defined(POV_PATTERN) && defined(POV_UV_MAPPING)
    // uv_mapping: the pattern reads the surface's uv coordinates (texture unit 0) as <u, v, 0>.
    povPatternPosition = povPatternMatrix * vec4(gl_MultiTexCoord0.xy, 0.0, 1.0);
#elif defined(POV_PATTERN)
    povPatternPosition = povPatternMatrix * vertex;
#endif
#ifdef POV_SELECT
    povSelectPosition = povSelectMatrix * vertex;
#endif
#ifdef POV_NORMAL
    povNPatternPosition = povNPatternMatrix * vertex;
    povLocalNormal = gl_Normal;
#endif
#ifdef POV_FLAT_COLOR
    povFlatColor =
        povEncodeOutput(povAmbientColor(povPigment, povOpacity(povPigment, povFilterTransmit)));
#endif
}
