#version 120
// osgPovMaterial surface fragment stage: POV-Ray 3.7's finish model for one plain layer and
// its lights, per pixel, in POV-Ray's world space (shared/docs/pov-model.md §1, §4, §3).
// Each #define switches on a term only the materials that use it pay for.
#pragma import_defines(POV_IMPOSTOR_SPHERE, POV_MIRROR, POV_REFLECTION, POV_CONSERVE_ENERGY, POV_FOG_COUNT, POV_LIGHT_COUNT, POV_LIGHT_PARALLEL, POV_LIGHT_SPOT, POV_LIGHT_CYLINDER, POV_LIGHT_FADE, POV_SHADOWS, POV_FAR_CUT, POV_PATTERN, POV_NORMAL, POV_DIFFUSE, POV_BACK_DIFFUSE, POV_BRILLIANCE, POV_PHONG, POV_SPECULAR, POV_METALLIC, POV_DOUBLE_ILLUMINATE, POV_TRANSPARENT, POV_CRAND, POV_REFLECTION_CUBE, POV_REFRACTION, POV_CUBE_INSIDE, POV_SELECT, POV_SELECT_MAP, POVS_PATTERN, POVG_PATTERN, POV_RADIOSITY, POV_RADIOSITY_PROBES, POV_IRID, POV_IRID_TURBULENCE)

#ifndef POV_LIGHT_COUNT
#define POV_LIGHT_COUNT 0
#endif

uniform mat4 osg_ViewMatrix;
uniform mat4 osg_ViewMatrixInverse;
// MaterialParams::drawSide: 1 the outside only, −1 the inside only, 0 both.
uniform float povDrawSide;

// Scene

// Material: pigment and finish, stored as POV-Ray stores them after parsing.
uniform vec3 povPigment;
uniform vec2 povFilterTransmit;
// This pixel's pigment: the solid one, or the pattern's colour here (set first in main).
vec3 povSurfacePigment;
uniform float povDiffuse;
uniform float povBackDiffuse;
uniform float povBrilliance;
uniform float povPhong;
uniform float povPhongSize;
uniform float povSpecular;
uniform float povSpecularExponent; // 1 / roughness
uniform float povMetallic;
#ifdef POV_CRAND
uniform float povCrand;

// A uniform random number in [0, 1) for this pixel and light: POV-Ray draws crand from its own
// random stream, which no rasterizer can replay, so the grain has the same distribution (and
// mean) but not the same pixels.
float povRandom(int light)
{
    vec3 p = vec3(gl_FragCoord.xy, float(light) + 0.5);
    return fract(sin(dot(p, vec3(12.9898, 78.233, 37.719))) * 43758.5453);
}
#endif

#if POV_LIGHT_COUNT > 0
// pov_light.glsl: light i's colour at P through its cone and fade, L towards it.
vec3 povLightArriving(int i, vec3 P, out vec3 L, out float dist);
uniform vec4 povLightParams[POV_LIGHT_COUNT]; // y: 0 for shadowless (no highlights)
#endif

#ifdef POV_SHADOWS
// osgShadowExt's pov_shadow.frag: the share of light i that reaches P (per channel), POV-Ray's
// average of its shadow rays to the light's samples; lightColor (attenuated) decides where
// POV-Ray's adaptive area lights subdivide.
vec3 povShadowTransmittance(int light, vec3 P, vec3 N, vec3 lightColor);
#endif

#ifdef POV_IMPOSTOR_SPHERE
// A sphere's box (pov_impostor.glsl): what the vertex stage interpolates for other surfaces is
// the sphere's, found per fragment at the top of main.
bool povImpostorCameraHit(bool bothSides, out vec3 point, out vec3 normal, out vec4 eyePoint,
                          out float depth);
vec4 povWorldPosition;
vec3 povWorldNormal;
vec3 povImpostorPoint;  // in the geometry's coordinates
vec3 povImpostorNormal; // the geometry's normal there
#else
varying vec4 povWorldPosition;
varying vec3 povWorldNormal;
#endif

const float POV_EPSILON = 1e-10;

// The unit direction of the camera ray through this fragment. Perspective: from the eye
// through the point (computed homogeneously, exact for points at infinity). Orthographic: the
// viewing axis; its sign follows the projection (POV-Ray's +z forward or OSG's −z).
vec3 povRayDirection()
{
    if (gl_ProjectionMatrix[3][3] == 1.0)
    {
        float forward = gl_ProjectionMatrix[2][2] > 0.0 ? 1.0 : -1.0;
        return normalize(mat3(osg_ViewMatrixInverse) * vec3(0.0, 0.0, forward));
    }
    vec3 eye = osg_ViewMatrixInverse[3].xyz;
    vec3 toPoint = povWorldPosition.xyz - eye * povWorldPosition.w;
    return normalize(toPoint * sign(povWorldPosition.w));
}

#if POV_LIGHT_COUNT > 0
// metallic: highlights take the pigment colour, fading to white at grazing angles (§1.8a).
vec3 povHighlightColor(vec3 lightColor, float cosAngle)
{
#ifdef POV_METALLIC
    float x = acos(clamp(cosAngle, -1.0, 1.0)) / 1.5707963267948966;
    float d = x - 1.12;
    float f = clamp(0.014567225 / (d * d) - 0.011612903, 0.0, 1.0);
    return lightColor * (vec3(1.0) + povMetallic * (1.0 - f) * (povSurfacePigment - vec3(1.0)));
#else
    return lightColor;
#endif
}

#ifdef POV_IRID
// finish irid (pov-model.md §1.9): amount, film thickness, the thickness's turbulence.
uniform vec4 povIrid;
uniform vec3 povIridWavelength; // global_settings irid_wavelength
#ifdef POV_IRID_TURBULENCE
uniform vec4 povFNoiseParams; // (w) the scene's noise generator
float povFNoise(vec3 p);
#endif

// POV-Ray's thin-film tint of light that arrives along L and leaves along the ray D at world
// point P: per channel 1 + amount · cos(2π · thickness · (|N·L| + |N·D|) / wavelength), the
// thickness varied by 1 + (2·Turbulence(P) − 1) · turbulence (five octaves, lambda 2, omega
// 0.5, as fog's turbulence sums them).
vec3 povIridTint(vec3 N, vec3 L, vec3 D, vec3 P)
{
    float film = povIrid.y;
#ifdef POV_IRID_TURBULENCE
    bool corrected = povFNoiseParams.w > 1.5;
    float n = povFNoise(P);
    float value = corrected ? clamp(2.0 * n - 0.5, 0.0, 1.0) : n;
    float l = 2.0;
    float o = 0.5;
    for (int k = 2; k <= 5; ++k)
    {
        n = povFNoise(P * l);
        value += o * (corrected ? 2.0 * n - 0.5 : n);
        l *= 2.0;
        o *= 0.5;
    }
    film *= 1.0 + (2.0 * value - 1.0) * povIrid.z;
#endif
    float phase = 6.283185307179586 * film * (abs(dot(N, L)) + abs(dot(N, D)));
    return vec3(1.0) + povIrid.x * cos(phase / povIridWavelength);
}
#endif

// One light's contribution (§1.4–§1.7): diffuse with brilliance, phong, specular.
vec3 povShadeLight(int i, vec3 P, vec3 N, vec3 D, float att)
{
    vec3 L;
    float dist;
    vec3 lightColor = povLightArriving(i, P, L, dist);
    if (max(lightColor.r, max(lightColor.g, lightColor.b)) <= 0.0 &&
        min(lightColor.r, min(lightColor.g, lightColor.b)) >= 0.0)
        return vec3(0.0);

    float NdotL = dot(N, L);
    bool backside = false;
#ifndef POV_DOUBLE_ILLUMINATE
    if (NdotL < POV_EPSILON)
    {
#ifdef POV_BACK_DIFFUSE
        backside = true;
#else
        return vec3(0.0);
#endif
    }
#endif

#ifdef POV_SHADOWS
    // A blocked light gives nothing, highlights included (§5). Ambient is never shadowed.
    lightColor *= povShadowTransmittance(i, P, N, lightColor);
    if (max(lightColor.r, max(lightColor.g, lightColor.b)) <= 0.0 &&
        min(lightColor.r, min(lightColor.g, lightColor.b)) >= 0.0)
        return vec3(0.0);
#endif

    vec3 result = vec3(0.0);
#ifdef POV_DIFFUSE
    float k = backside ? povBackDiffuse : povDiffuse;
    float c = abs(NdotL);
#ifdef POV_BRILLIANCE
    // pow(0, 0) is undefined in GLSL; POV-Ray's C pow gives 1, which the tiny base keeps.
    c = pow(max(c, 1e-30), povBrilliance);
#endif
    float intensity = c * k * att;
#ifdef POV_CRAND
    intensity -= povRandom(i) * povCrand;
#endif
    if (k > 0.0)
        result += intensity * povSurfacePigment * lightColor;
#endif

    if (!backside && povLightParams[i].y > 0.5)
    {
#ifdef POV_PHONG
        vec3 R = D - 2.0 * dot(D, N) * N;
        float cosR = dot(R, L);
        if (cosR > 0.0 && !(povPhongSize >= 60.0 && cosR <= 0.0008))
            result += povPhong * pow(cosR, povPhongSize) * povHighlightColor(lightColor, NdotL);
#endif
#ifdef POV_SPECULAR
        vec3 H = 0.5 * (L - D);
        float lengthH = length(H);
        if (lengthH > 0.0)
        {
            float cosH = dot(H, N) / lengthH;
            if (cosH > 0.0)
                result += povSpecular * pow(cosH, povSpecularExponent) *
                          povHighlightColor(lightColor, NdotL);
        }
#endif
    }
#ifdef POV_IRID
    result *= povIridTint(N, L, D, P);
#endif
    return result;
}
#endif

vec3 povEncodeOutput(vec3 c);
float povOpacity(vec3 pigment, vec2 ft);
vec3 povAmbientColor(vec3 pigment, float opacity);
#ifdef POV_NORMAL
vec3 povPerturbedNormal(bool back);
#ifdef POV_IMPOSTOR_SPHERE
vec3 povPerturbedNormalAt(bool back, vec3 localNormal, vec4 patternPosition);
uniform mat4 povNPatternMatrix;
#endif
#endif
#ifdef POV_RADIOSITY
#ifndef POV_RADIOSITY_PROBES
#define POV_RADIOSITY_PROBES 1
#endif
// The light gathered at the scene's radiosity probes along each normal, brightness included
// (RadiosityGather): the mean of a cosine-weighted hemisphere of radiosity rays. One row of six
// 8×8 faces per probe; the texel at (s, t) of face k lies along axis + (2s − 1)·S + (2t − 1)·T
// of the frame pov_radiosity_gather.frag writes it with.
uniform sampler2D povRadiosity;
// Each probe's place and, in w, the distance the probes blend over.
uniform vec4 povRadiosityProbe[POV_RADIOSITY_PROBES];

// What probe `probe` gathered along unit direction N.
vec3 povRadiosityOf(int probe, vec3 N)
{
    vec3 a = abs(N);
    float face;
    vec3 S;
    vec3 T;
    float along;
    if (a.x >= a.y && a.x >= a.z)
    {
        face = N.x > 0.0 ? 0.0 : 1.0;
        along = a.x;
        S = vec3(0.0, 0.0, N.x > 0.0 ? -1.0 : 1.0);
        T = vec3(0.0, -1.0, 0.0);
    }
    else if (a.y >= a.z)
    {
        face = N.y > 0.0 ? 2.0 : 3.0;
        along = a.y;
        S = vec3(1.0, 0.0, 0.0);
        T = vec3(0.0, 0.0, N.y > 0.0 ? 1.0 : -1.0);
    }
    else
    {
        face = N.z > 0.0 ? 4.0 : 5.0;
        along = a.z;
        S = vec3(N.z > 0.0 ? 1.0 : -1.0, 0.0, 0.0);
        T = vec3(0.0, -1.0, 0.0);
    }
    vec2 st = 0.5 + 0.5 * vec2(dot(N, S), dot(N, T)) / along;
    // Within the face's texel centres: linear filtering never reads a neighbouring face.
    vec2 texel = clamp(st * 8.0, vec2(0.5), vec2(7.5)) + vec2(face, float(probe)) * 8.0;
    return texture2D(povRadiosity, texel / vec2(48.0, 8.0 * float(POV_RADIOSITY_PROBES))).rgb;
}

// The probes' light at P along N, each weighted by its nearness (over the blending distance)
// and by the side of the surface it lies on (a probe behind it sees what P cannot).
vec3 povRadiosityAt(vec3 P, vec3 N)
{
#if POV_RADIOSITY_PROBES == 1
    return povRadiosityOf(0, N);
#else
    vec3 sum = vec3(0.0);
    float total = 0.0;
    for (int k = 0; k < POV_RADIOSITY_PROBES; ++k)
    {
        vec3 toProbe = povRadiosityProbe[k].xyz - P;
        float d2 = dot(toProbe, toProbe);
        float blend = povRadiosityProbe[k].w;
        float side = 0.5 + 0.5 * dot(toProbe, N) / max(sqrt(d2), 1e-30);
        float w = (side * side + 0.05) / (d2 + 0.0625 * blend * blend);
        sum += w * povRadiosityOf(k, N);
        total += w;
    }
    return sum / max(total, 1e-30);
#endif
}
#endif
#ifdef POV_MIRROR
// The mirror (unit normal, d): n·p = d, reflecting towards n·p > d (PlanarMirror).
uniform vec4 povMirrorPlane;
#endif

#if (defined(POV_REFLECTION_CUBE) || defined(POV_REFRACTION)) && !defined(POV_MIRROR)
// A curved mirror: the cube map of what its centre sees (colour, and distance in alpha).
uniform samplerCube povReflectionCube;
uniform vec3 povReflectionCubeCentre;

// Where the ray p + t·R (p relative to the cube's centre) meets what a cube holds distances
// of, as a direction from the centre: the distance stored along a direction is taken as a
// sphere around the centre that the ray must meet, and the direction to that meeting point is
// read again (Szirmay-Kalos et al., "Approximate ray-tracing on the GPU with distance
// impostors", 2005). Six steps remove most of the
// parallax of near objects (three: 32.0 dB, six: 33.7 dB on a test scene, README); far ones
// (the sky: 65504) need none.
vec3 povImpostorWalk(samplerCube distances, vec3 p, vec3 R)
{
    vec3 direction = R;
    for (int k = 0; k < 6; ++k)
    {
        float d = textureCube(distances, direction).a;
        float b = dot(p, R);
        float t = -b + sqrt(max(b * b - dot(p, p) + d * d, 0.0));
        direction = p + t * R;
    }
    return direction;
}

// The colour the reflected ray P + t·R meets in the surroundings' cube.
vec3 povCubeReflected(vec3 P, vec3 R)
{
    vec3 direction = povImpostorWalk(povReflectionCube, P - povReflectionCubeCentre, R);
    return textureCube(povReflectionCube, direction).rgb;
}
#endif

#if defined(POV_REFRACTION) && !defined(POV_MIRROR)
// The object's own surface seen from the cube's centre (CubeMirror::setInside): outward normal
// and distance, where a refracted ray leaves it.
uniform samplerCube povInsideCube;
uniform float povIor;
uniform vec3 povFadeColor;
uniform vec2 povFade; // fade_distance, fade_power (0: none)

// The transmitted ray through a refracting object (pov-model.md §1.11): bent into it at P
// (Heckbert's formula, GLSL's refract), out at Q, where the object's own distance cube says it
// leaves (`inward`: the far side's normal, facing the ray), bent again (or reflected inside at
// total internal reflection), then read from the surroundings' cube: returns what it meets
// there; `fade` is the interior's over the way inside.
vec3 povRefracted(vec3 P, vec3 D, vec3 N, out vec3 T, out vec3 Q, out vec3 inward,
                  out vec3 fade)
{
    T = refract(D, N, 1.0 / povIor);
    vec3 direction = povImpostorWalk(povInsideCube, P - povReflectionCubeCentre, T);
    vec4 exit = textureCube(povInsideCube, direction);
    if (exit.a <= 0.0 || dot(exit.xyz, exit.xyz) == 0.0)
    {
        // The walk left the surfaces the cube holds: the cube's own distance along T.
        exit = textureCube(povInsideCube, T);
        direction = T * exit.a;
    }
    if (exit.a <= 0.0 || dot(exit.xyz, exit.xyz) == 0.0)
    {
        // The cube's centre sees no far side there (a holed or folded object, its centre
        // outside it): the refracted ray goes on from P, not bent again.
        Q = P;
        inward = -N;
        fade = vec3(1.0);
        return povCubeReflected(P, T);
    }
    Q = povReflectionCubeCentre + direction;
    inward = -normalize(exit.xyz);
    vec3 leaving = refract(T, inward, povIor);
    if (dot(leaving, leaving) == 0.0)
        leaving = reflect(T, inward);
    fade = vec3(1.0);
    if (povFade.x > 0.0 && povFade.y > 0.0)
    {
        float d = length(Q - P) / povFade.x;
        fade = povFade.y >= 1000.0 ? exp(-(vec3(1.0) - povFadeColor) * d)
                                   : povFadeColor + (vec3(1.0) - povFadeColor) /
                                                        (1.0 + pow(d, povFade.y));
    }
    return povCubeReflected(Q, leaving);
}
#endif

#if defined(POV_REFLECTION) && !defined(POV_MIRROR)
#ifndef POV_REFLECTION_CUBE
// A planar mirror: the mirror pass's image of the reflected rays, read at this pixel.
uniform sampler2D povMirrorMap;
#endif
uniform vec3 povReflectionMin;
uniform vec3 povReflectionMax;
uniform vec4 povReflectionParams; // falloff, 1 / exponent, metallic, fresnel's ior (0: none)
#ifdef POV_IMPOSTOR_SPHERE
vec4 povScreenPosition;
#else
varying vec4 povScreenPosition;
#endif

#if defined(POV_NORMAL) && !defined(POV_REFLECTION_CUBE)

// A bumped planar mirror: where the ray reflected by the tilted normal N meets the mirrored
// scene. The mirror image holds, with each colour, the reflected ray's length from the eye's
// mirror image (the eye's way to the mirror, then beyond); walked along the tilted ray from the
// flat reflection's length, mirrored back through the plane and projected as the image was,
// twice (the second from the length found there). Exact for a flat normal.
vec2 povBumpedMirrorUv(vec2 uv, vec3 D, vec3 N)
{
    vec3 P = povWorldPosition.xyz / povWorldPosition.w;
    vec3 plane = normalize(povWorldNormal);
    if (dot(plane, D) > 0.0)
        plane = -plane;
    vec3 R = D - 2.0 * dot(D, N) * N;
    // A normal tilted past the plane still reflects to the eye's side.
    R -= 2.0 * min(dot(R, plane), 0.0) * plane;
    float toMirror = length(P - osg_ViewMatrixInverse[3].xyz);
    for (int i = 0; i < 2; ++i)
    {
        float beyond = texture2D(povMirrorMap, uv).a - toMirror;
        beyond = beyond > 0.0 ? beyond : 6.0e4;
        vec3 Q = P + R * beyond;
        vec3 image = Q - 2.0 * dot(Q - P, plane) * plane;
        vec4 clip = gl_ProjectionMatrix * (osg_ViewMatrix * vec4(image, 1.0));
        if (clip.w <= 0.0)
            break;
        uv = clamp(clip.xy / clip.w * 0.5 + 0.5, vec2(0.0), vec2(1.0));
    }
    return uv;
}
#endif

// What the reflected ray adds (pov-model.md §1.10): the reflectivity from its minimum facing
// the ray to its maximum at grazing angles, tinted by the pigment with metallic.
vec3 povReflected(vec3 D, vec3 N, out vec3 reflectivity)
{
    float c = clamp(-dot(D, N), 0.0, 1.0);
    float frac = pow(1.0 - c, povReflectionParams.x);
    if (povReflectionParams.w > 0.0)
    {
        // fresnel: the dielectric's reflectance at the interior's ior (total internal
        // reflection gives the maximum).
        float n = povReflectionParams.w;
        float g2 = n * n + c * c - 1.0;
        if (g2 <= 0.0)
            frac = 1.0;
        else
        {
            float g = sqrt(g2);
            float a = (g - c) / (g + c);
            float b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0);
            frac = clamp(0.5 * a * a * (1.0 + b * b), 0.0, 1.0);
        }
    }
    reflectivity = frac * povReflectionMax + (1.0 - frac) * povReflectionMin;
    if (povReflectionParams.z != 0.0)
    {
        float x = acos(c) / 1.5707963267948966;
        float d = x - 1.12;
        float f = clamp(0.014567225 / (d * d) - 0.011612903, 0.0, 1.0);
        reflectivity *= vec3(1.0) + povReflectionParams.z * (1.0 - f) *
                                        (povSurfacePigment - vec3(1.0));
    }
#ifdef POV_REFLECTION_CUBE
    vec3 reflected = povCubeReflected(povWorldPosition.xyz / povWorldPosition.w,
                                      D - 2.0 * dot(D, N) * N);
#else
    vec2 uv = povScreenPosition.xy / povScreenPosition.w * 0.5 + 0.5;
#ifdef POV_NORMAL
    uv = povBumpedMirrorUv(uv, D, N);
#endif
    vec3 reflected = texture2D(povMirrorMap, uv).rgb;
#endif
    if (povReflectionParams.y != 1.0)
        reflected = pow(max(reflected, vec3(0.0)), vec3(povReflectionParams.y));
    return reflectivity * reflected;
}
#endif

#ifdef POV_FOG_COUNT
vec3 povApplyFog(vec3 c, vec3 origin, vec3 dir, float depth);

// This pixel's colour seen through the fog: the camera ray from its origin (the eye, or the
// image plane for an orthographic camera) to the surface.
vec3 povFogged(vec3 color)
{
    vec3 P = povWorldPosition.xyz / povWorldPosition.w;
    vec3 D = povRayDirection();
    vec3 eye = osg_ViewMatrixInverse[3].xyz;
    if (gl_ProjectionMatrix[3][3] == 1.0)
    {
        float depth = dot(P - eye, D);
        eye = P - depth * D;
    }
#ifdef POV_MIRROR
    // A reflected ray starts on the mirror: the eye's way to it is fogged in the main pass.
    // A cube mirror's passes have no plane: their rays start at the eye, the cube's centre.
    if (dot(povMirrorPlane.xyz, povMirrorPlane.xyz) > 0.0)
        eye += D * ((povMirrorPlane.w - dot(eye, povMirrorPlane.xyz)) /
                    dot(D, povMirrorPlane.xyz));
#endif
    return povApplyFog(color, eye, D, length(P - eye));
}
#endif
#ifdef POV_PATTERN
void povPatternPigment(out vec3 rgb, out vec2 ft);
#ifdef POV_IMPOSTOR_SPHERE
void povPatternPigmentAt(vec3 p, out vec3 rgb, out vec2 ft);
uniform mat4 povPatternMatrix;
#endif
#elif POV_LIGHT_COUNT == 0 && !defined(POV_FOG_COUNT) && !defined(POV_TRANSPARENT) && !defined(POV_RADIOSITY)
// Without lights a solid pigment is the same all over a surface: the vertex stage computed it.
#define POV_FLAT_COLOR
varying vec3 povFlatColor;
#endif

#ifdef POV_SELECT
#ifdef POV_IMPOSTOR_SPHERE
uniform mat4 povSelectMatrix;
vec4 povSelectPosition;
#else
varying vec4 povSelectPosition;
#endif
#ifdef POV_SELECT_MAP
// An entry of a texture_map: the map's pattern (its POVS_ copy) gives, in red, this entry's
// weight and, in green, the weight of the entries drawn before it (MaterialParams::selectMap).
// An average's entry has one weight everywhere instead (povSelectWeight ≥ 0).
#ifdef POVS_PATTERN
void povSPatternPigmentAt(vec3 p, out vec3 rgb, out vec2 ft);
#endif
#ifdef POVG_PATTERN
// An entry of a texture map that is an entry of another: drawn only where the outer weighs.
void povGPatternPigmentAt(vec3 p, out vec3 rgb, out vec2 ft);
uniform mat4 povGPatternMatrix;
#endif
uniform float povSelectWeight;
#else
// A checker of textures: this material is drawn in the cells whose parity is povSelectCell.
uniform float povSelectCell;

// POV-Ray's checker cell, its boundaries shifted as pov_pattern.frag's povCell does.
float povSelectParity(vec3 p)
{
    vec3 shifted = p + 1e-5 * (vec3(1.0) + abs(p));
    vec3 cell = floor(shifted);
    return mod(cell.x + cell.y + cell.z, 2.0);
}
#endif
#endif

#ifdef POV_TRANSPARENT
// pov_transparency.frag: what was drawn behind this pixel, in working values.
vec3 povBehind();
// Set by the draw (TransparencyDraw): −1 draws only the sides that face away from the ray,
// +1 only those that face it, 0 both.
uniform float povFacing;
#endif

#ifdef POV_IMPOSTOR_SPHERE
// This fragment's point of the sphere, and where it is in the depth buffer: what the other
// surfaces' vertex stage interpolates.
void povImpostorSurface()
{
#ifdef POV_TRANSPARENT
    const bool bothSides = true; // its far side shows through its near one (TransparencyDraw)
#else
    const bool bothSides = false;
#endif
    vec4 eyePoint;
    float depth;
    if (!povImpostorCameraHit(bothSides, povImpostorPoint, povImpostorNormal, eyePoint, depth))
        discard;
    gl_FragDepth = depth;
    povWorldPosition = osg_ViewMatrixInverse * eyePoint;
    povWorldNormal = (vec4(gl_NormalMatrix * povImpostorNormal, 0.0) * osg_ViewMatrix).xyz;
#if defined(POV_REFLECTION) && !defined(POV_MIRROR)
    povScreenPosition = gl_ProjectionMatrix * eyePoint;
#endif
#ifdef POV_SELECT
    povSelectPosition = povSelectMatrix * vec4(povImpostorPoint, 1.0);
#endif
}
#endif

// What the slope pattern reads (pov_pattern.frag): the surface's world normal facing the ray,
// and its world point.
vec3 osgPovSlopeNormal;
vec3 osgPovSlopePoint;

void main()
{
#ifdef POV_IMPOSTOR_SPHERE
    povImpostorSurface();
#endif
    osgPovSlopePoint = povWorldPosition.xyz / povWorldPosition.w;
    osgPovSlopeNormal = normalize(povWorldNormal);
    if (dot(osgPovSlopeNormal, povRayDirection()) > 0.0)
        osgPovSlopeNormal = -osgPovSlopeNormal;
#ifdef POV_CUBE_INSIDE
    // A refracting object's own surface seen from inside (CubeMirror::setInside): where rays
    // leave it, and its outward normal there.
    gl_FragColor = vec4(normalize(povWorldNormal),
                        length(povWorldPosition.xyz / povWorldPosition.w -
                               osg_ViewMatrixInverse[3].xyz));
    return;
#endif
    // interior_texture: the outside's material and the inside's each draw their own side.
    if (povDrawSide != 0.0 &&
        (dot(normalize(povWorldNormal), povRayDirection()) > 0.0) == (povDrawSide > 0.0))
        discard;
#ifdef POV_SELECT
#ifdef POV_SELECT_MAP
    // POV-Ray blends the shaded colours of the two entries around the pattern's value.
    float mapWeight = povSelectWeight;
#ifdef POVG_PATTERN
    {
        vec4 gatePoint = povGPatternMatrix * povSelectPosition;
        vec3 gate;
        vec2 unused;
        povGPatternPigmentAt(gatePoint.xyz / gatePoint.w, gate, unused);
        if (gate.r <= 0.0)
            discard;
    }
#endif
#ifdef POVS_PATTERN
    if (mapWeight < 0.0)
    {
        vec3 weights;
        vec2 unused;
        povSPatternPigmentAt(povSelectPosition.xyz / povSelectPosition.w, weights, unused);
        if (weights.r <= 0.0)
            discard;
        // Where no entry before it weighs, it is the first drawn here: all of it.
        mapWeight = weights.g > 0.0 ? weights.r : 1.0;
    }
#endif
#else
    if (abs(povSelectParity(povSelectPosition.xyz / povSelectPosition.w) - povSelectCell) > 0.5)
        discard;
#endif
#endif
#ifdef POV_MIRROR
    // The mirror pass shows only what lies in front of the mirror.
    vec3 mirrored = povWorldPosition.xyz / povWorldPosition.w;
    if (dot(mirrored, povMirrorPlane.xyz) < povMirrorPlane.w)
        discard;
#endif
#ifdef POV_FAR_CUT
    // POV-Ray ignores every intersection farther than 10^7 along the ray (its MAX_DISTANCE;
    // checked with povray): huge scenes and planes end there, showing the background. Only
    // surfaces that reach that far get this test (a discard costs early depth testing).
    vec3 farPoint = povWorldPosition.xyz / povWorldPosition.w;
    if (!(dot(farPoint - osg_ViewMatrixInverse[3].xyz, povRayDirection()) <= 1e7))
        discard;
#endif
#ifdef POV_TRANSPARENT
    // A see-through surface is drawn twice, its far sides first (TransparencyDraw).
    float facingAway = dot(povWorldNormal, povRayDirection());
    if (povFacing * facingAway > 0.0)
        discard;
#if defined(POV_REFRACTION) && !defined(POV_MIRROR)
    // A refracting one only where the ray enters: its far side is on the refracted way.
    if (facingAway > 0.0)
        discard;
#endif
#endif
#ifdef POV_FLAT_COLOR
    gl_FragColor = vec4(povFlatColor, 1.0);
#else
    vec2 ft = povFilterTransmit;
#if defined(POV_PATTERN) && defined(POV_IMPOSTOR_SPHERE)
    vec4 patternPoint = povPatternMatrix * vec4(povImpostorPoint, 1.0);
    povPatternPigmentAt(patternPoint.xyz / patternPoint.w, povSurfacePigment, ft);
#elif defined(POV_PATTERN)
    povPatternPigment(povSurfacePigment, ft);
#else
    povSurfacePigment = povPigment;
#endif
    float att = povOpacity(povSurfacePigment, ft);
    vec3 color = povAmbientColor(povSurfacePigment, att);
#if POV_LIGHT_COUNT > 0 || ((defined(POV_REFLECTION) || defined(POV_REFRACTION)) && !defined(POV_MIRROR)) || defined(POV_RADIOSITY)
    vec3 D = povRayDirection();
    vec3 P = povWorldPosition.xyz / povWorldPosition.w;
    vec3 N = normalize(povWorldNormal);
    // POV-Ray shades the side that faces the ray: the surface's own normal decides the side.
    bool back = dot(N, D) > 0.0;
#ifdef POV_NORMAL
    // POV-Ray turns the surface's normal to the ray first, then tilts it (pov-model.md §1).
#ifdef POV_IMPOSTOR_SPHERE
    N = povPerturbedNormalAt(back, povImpostorNormal,
                             povNPatternMatrix * vec4(povImpostorPoint, 1.0));
#else
    N = povPerturbedNormal(back);
#endif
#else
    if (back)
        N = -N;
#endif
#endif
#ifdef POV_RADIOSITY
    // In place of ambient (3.7 scenes) or beside it: P ⊙ gathered · att · raw diffuse (§1.3).
    color += povSurfacePigment * povRadiosityAt(P, N) * (povDiffuse * att);
#endif
#if POV_LIGHT_COUNT > 0
    for (int i = 0; i < POV_LIGHT_COUNT; ++i)
        color += povShadeLight(i, P, N, D, att);
#endif
#if defined(POV_REFLECTION) && !defined(POV_MIRROR)
    vec3 reflectivity;
#ifdef POV_IRID
    // The reflected ray's colour is tinted as light arriving along it (POV-Ray's trace).
    color += povReflected(D, N, reflectivity) * povIridTint(N, reflect(D, N), D, P);
#else
    color += povReflected(D, N, reflectivity);
#endif
#endif
#ifdef POV_TRANSPARENT
    // What lies behind (or the layers below) shows through the pigment's filter and transmit
    // (pov-model.md §1.11): result = C + (P·filter + transmit)·behind. Fog is affine in the
    // colour, fog(x) = T·x + A, and the colour behind was fogged from the eye already:
    // fog(C + f·fogFromHere(B)) = fog(C) + f·(behind − A), with A = fog(0).
    vec3 through = povSurfacePigment * ft.x + vec3(ft.y);
#if defined(POV_CONSERVE_ENERGY) && defined(POV_REFLECTION) && !defined(POV_MIRROR)
    through *= min(vec3(1.0), vec3(1.0) - reflectivity);
#endif
#if defined(POV_REFRACTION) && !defined(POV_MIRROR)
    // The far side is shaded where the ray leaves (lit through the object's own shadow) and
    // filters what lies beyond; the cube's colours are fogged from its centre.
    vec3 T, Q, inward, fade;
    vec3 beyond = povRefracted(P, D, N, T, Q, inward, fade);
    vec3 farSide = povAmbientColor(povSurfacePigment, att);
#if POV_LIGHT_COUNT > 0
    for (int i = 0; i < POV_LIGHT_COUNT; ++i)
        farSide += povShadeLight(i, Q, inward, T, att);
#endif
    color += through * fade * (farSide + through * beyond);
#ifdef POV_FOG_COUNT
    color = povFogged(color);
#endif
#elif defined(POV_FOG_COUNT)
    color = povFogged(color) + through * (povBehind() - povFogged(vec3(0.0)));
#else
    color += through * povBehind();
#endif
#elif defined(POV_FOG_COUNT)
    color = povFogged(color);
#endif
#if defined(POV_SELECT_MAP) && defined(POV_TRANSPARENT)
    // Over the entries drawn before it (fogged alike: the blend of fogged colours is exact).
    color = mix(povBehind(), color, mapWeight);
#endif
    gl_FragColor = vec4(povEncodeOutput(color), 1.0);
#endif
#ifdef POV_MIRROR
    // A reflection pass keeps each pixel's distance from its eye: a cube mirror's lookup
    // walks its reflected ray with it (half floats hold up to 65504).
    gl_FragColor.a =
        min(length(povWorldPosition.xyz / povWorldPosition.w - osg_ViewMatrixInverse[3].xyz),
            6.0e4);
#endif
}
