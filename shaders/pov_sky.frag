#version 120
// osgPovMaterial sky: the sky_sphere's pigment at the ray's unit direction, composed in
// POV-Ray 3.7's way over the background: P.rgb · (1 − f − t) · emission + background · (P.rgb·f + t)
// (pov-model.md §8). The sky is not lit.
#pragma import_defines(POV_PATTERN, POV_FOG_COUNT, POV_MIRROR)

uniform mat4 osg_ViewMatrixInverse;
uniform vec3 povPigment;
uniform vec2 povFilterTransmit;
uniform vec3 povSkyEmission;
uniform vec3 povSkyBackground; // linear, composed over black

varying vec4 povSkyPoint;
#if defined(POV_FOG_COUNT) && defined(POV_MIRROR)
uniform vec4 povMirrorPlane;
#endif

vec3 povEncodeOutput(vec3 c);
#ifdef POV_FOG_COUNT
vec3 povApplyFog(vec3 c, vec3 origin, vec3 dir, float depth);
#endif
#ifdef POV_PATTERN
// Unit world direction, taken as a point through the inverse sky and pigment transforms.
uniform mat4 povPatternMatrix;
void povPatternPigmentAt(vec3 p, out vec3 rgb, out vec2 ft);
#endif

void main()
{
    vec3 rgb = povPigment;
    vec2 ft = povFilterTransmit;
    vec3 direction;
    // Where the ray starts: the eye, or this pixel on the image plane (orthographic).
    vec3 origin = osg_ViewMatrixInverse[3].xyz;
    if (gl_ProjectionMatrix[3][3] == 1.0)
    {
        // Orthographic: every ray runs along the view direction.
        float forward = gl_ProjectionMatrix[2][2] > 0.0 ? 1.0 : -1.0;
        direction = normalize(mat3(osg_ViewMatrixInverse) * vec3(0.0, 0.0, forward));
        vec3 onPlane = povSkyPoint.xyz / povSkyPoint.w;
        origin = onPlane - dot(onPlane - origin, direction) * direction;
    }
    else
    {
        direction = normalize((povSkyPoint.xyz - origin * povSkyPoint.w) * sign(povSkyPoint.w));
    }
#ifdef POV_PATTERN
    povPatternPigmentAt((povPatternMatrix * vec4(direction, 1.0)).xyz, rgb, ft);
#endif
    vec3 transmitted = rgb * ft.x + vec3(ft.y);
    vec3 c = rgb * (1.0 - ft.x - ft.y) * povSkyEmission + povSkyBackground * transmitted;
#ifdef POV_FOG_COUNT
#ifdef POV_MIRROR
    // A reflected ray starts on the mirror (PlanarMirror), or at a CubeMirror's centre.
    if (dot(povMirrorPlane.xyz, povMirrorPlane.xyz) > 0.0)
        origin += direction * ((povMirrorPlane.w - dot(origin, povMirrorPlane.xyz)) /
                               dot(direction, povMirrorPlane.xyz));
#endif
    c = povApplyFog(c, origin, direction, -1.0); // a ray that hits nothing
#endif
    gl_FragColor = vec4(povEncodeOutput(c), 1.0);
#ifdef POV_MIRROR
    gl_FragColor.a = 6.0e4; // no distance: a CubeMirror's lookup needs no parallax here
#endif
}
