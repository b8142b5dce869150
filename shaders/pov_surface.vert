#version 120
// osgPovMaterial surface vertex stage: hands the fragment stage POV-Ray world-space data.
// World space is recovered from OSG's view matrix uniforms, so any viewer and manipulator works.

uniform mat4 osg_ViewMatrix;
uniform mat4 osg_ViewMatrixInverse;

// Homogeneous: infinite planes have vertices at infinity (w = 0); the fragment stage divides.
varying vec4 povWorldPosition;
varying vec3 povWorldNormal;

void main()
{
    vec4 eyePosition = gl_ModelViewMatrix * gl_Vertex;
    povWorldPosition = osg_ViewMatrixInverse * eyePosition;
    // The inverse transpose of (viewInverse · modelView) is transpose(view) · gl_NormalMatrix;
    // "v * M" is transpose(M) · v. Exact even when the view matrix is not orthonormal.
    povWorldNormal = (vec4(gl_NormalMatrix * gl_Normal, 0.0) * osg_ViewMatrix).xyz;
    gl_Position = gl_ProjectionMatrix * eyePosition;
}
