#version 120
// osgPovMaterial sky: the sky_sphere's pigments at the ray's unit direction, composed as
// POV-Ray composes them over the background (pov-model.md §8), from the last pigment written
// (on top) down: 3.7 adds each layer's P.rgb · (1 − f − t) · emission through what the layers
// above let through, and multiplies that by P.rgb·f + t; before 3.7 (POV_SKY_LEGACY) the
// opacity is scaled by the summed filter and transmit of all layers above, and the colour they
// let through by their product's filter colour. With one layer both give
// P.rgb · (1 − f − t) · emission + background · (P.rgb·f + t). The sky is not lit.
#pragma import_defines(POV_SKY_LAYERS, POV_SKY_LEGACY, POV_FOG_COUNT, POV_MIRROR)

// osgUtil's GLObjectsVisitor compiles a program once without its StateSet's defines; that
// copy is never drawn, but it must compile.
#ifndef POV_SKY_LAYERS
#define POV_SKY_LAYERS 1
#endif

uniform mat4 osg_ViewMatrixInverse;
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
// Pigment k (0 is the first written) at the unit direction; the program's generated
// dispatcher calls layer k's copy of pov_sky_layer.frag.
void povSkyPigment(int k, vec3 direction, out vec3 rgb, out vec2 ft);

void main()
{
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
    vec3 c = vec3(0.0);
#ifdef POV_SKY_LEGACY
    vec3 filterColour = vec3(1.0);
    vec2 filterTransmit = vec2(1.0);
    float through = 1.0;
#else
    vec3 through = vec3(1.0);
#endif
    for (int i = 0; i < POV_SKY_LAYERS; ++i)
    {
        vec3 rgb;
        vec2 ft;
        povSkyPigment(POV_SKY_LAYERS - 1 - i, direction, rgb, ft);
        c += rgb * (1.0 - ft.x - ft.y) * through;
#ifdef POV_SKY_LEGACY
        filterColour *= rgb;
        filterTransmit *= ft;
        through = abs(filterTransmit.x) + abs(filterTransmit.y);
#else
        through *= rgb * ft.x + vec3(ft.y);
#endif
    }
#ifdef POV_SKY_LEGACY
    c = c * povSkyEmission +
        povSkyBackground * (filterColour * filterTransmit.x + vec3(filterTransmit.y));
#else
    c = c * povSkyEmission + povSkyBackground * through;
#endif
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
