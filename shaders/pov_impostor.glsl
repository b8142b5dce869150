#version 120
// Ray-cast sphere impostors (POV_IMPOSTOR_SPHERE): the geometry is a box around a sphere, and
// each fragment of the box intersects the camera's ray with the true sphere, so that the
// silhouette, depth and normal are exact at every pixel, from 12 triangles (impostorbench
// measured them against tessellated spheres). Linked into the surface programs' two
// stages and the shadow-caster programs' fragment stage; the vertex stages hand over the two
// varyings.
#pragma import_defines(POV_IMPOSTOR_SPHERE)

#ifdef POV_IMPOSTOR_SPHERE
varying vec4 povImpostorEye;    // the box's point, in eye coordinates
varying vec4 povImpostorSphere; // the sphere's centre and radius, in the geometry's coordinates

// Vertex stage: whether a vertex belongs to a face of the box that turns away from the eye
// while the eye and the near plane lie outside the box. An opaque sphere shows through the
// near faces alone then, so those far faces can be dropped: half the fragments that would cast
// rays (the vertex's face's outward normal and the sphere are in the geometry's coordinates).
bool povImpostorFarFace(vec3 vertex, vec3 faceNormal, vec4 sphere)
{
    if (gl_ProjectionMatrix[3][3] != 0.0)
        return false; // orthographic: every face is kept
    vec3 eye = gl_ModelViewMatrixInverse[3].xyz - sphere.xyz;
    vec3 corner = vertex - sphere.xyz;
    float extent = max(abs(corner.x), max(abs(corner.y), abs(corner.z)));
    // How far the near plane's corners lie from the eye, in eye units (any perspective
    // projection, off-centre and either handedness), then at most in the geometry's.
    mat4 P = gl_ProjectionMatrix;
    float nearPlane = abs(P[3][2]) / (abs(P[2][2]) + 1.0);
    float tx = (1.0 + abs(P[2][0])) / abs(P[0][0]);
    float ty = (1.0 + abs(P[2][1])) / abs(P[1][1]);
    mat3 toLocal = mat3(gl_ModelViewMatrixInverse);
    float reach = nearPlane * sqrt(1.0 + tx * tx + ty * ty) *
                  sqrt(dot(toLocal[0], toLocal[0]) + dot(toLocal[1], toLocal[1]) +
                       dot(toLocal[2], toLocal[2]));
    vec3 away = abs(eye) - vec3(extent + reach);
    return max(away.x, max(away.y, away.z)) > 0.0 && dot(faceNormal, corner - eye) > 0.0;
}

// Vertex stage: the clip position of an opaque sphere's box vertex, or one beyond the far
// plane (no fragments) for a far face it does without (povImpostorFarFace).
vec4 povImpostorClipPosition(vec4 clipPosition, vec3 vertex, vec3 faceNormal, vec4 sphere)
{
    return povImpostorFarFace(vertex, faceNormal, sphere) ? vec4(0.0, 0.0, 2.0, 1.0)
                                                          : clipPosition;
}

// Fragment stage: whether the eye-space point lies between the near and far planes (a depth the camera keeps).
bool povImpostorKept(vec3 eyePoint)
{
    vec4 clip = gl_ProjectionMatrix * vec4(eyePoint, 1.0);
    return clip.w > 0.0 && abs(clip.z) <= clip.w;
}

// The camera's ray through this fragment against the sphere: false where it shows nothing here.
// Rays start at `viewer` (eye coordinates: the eye, or a shadow map's light sample), or with
// `orthographic` on its plane and run along its z axis the way `forward` (±1) says. The box's near faces show the sphere's near side. Its far faces show the
// sphere where no near face is drawn (the eye within the box, or the near plane through it),
// and with `bothSides` also its far side (see-through surfaces, shadows filtered twice).
// Returns the point in the geometry's coordinates, its outward unit normal there and the
// point in eye coordinates.
bool povImpostorHit(bool orthographic, float forward, bool bothSides, vec3 viewer,
                    out vec3 point, out vec3 normal, out vec4 eyePoint)
{
    vec3 e = povImpostorEye.xyz / povImpostorEye.w;
    // The ray is taken through the box's point, which lies near the sphere: a viewer far off
    // (a shadow map's light, 10^5 units away) enters only its direction.
    vec3 eyeOrigin = e;
    vec3 eyeDirection = orthographic ? vec3(0.0, 0.0, forward) : e - viewer;
    // The same ray in the geometry's coordinates, relative to the sphere's centre (the ray's
    // parameter t is the same in both spaces: the model-view matrix is affine).
    vec3 centre = povImpostorSphere.xyz;
    float radius = povImpostorSphere.w;
    vec4 origin4 = gl_ModelViewMatrixInverse * vec4(eyeOrigin, 1.0);
    vec3 o = origin4.xyz / origin4.w - centre;
    vec3 d = mat3(gl_ModelViewMatrixInverse) * eyeDirection;
    // Roots from the ray's point nearest the centre, so that the square root subtracts numbers
    // of the sphere's size, not the eye's distance (Haines et al., Ray Tracing Gems ch. 7).
    float dd = dot(d, d);
    float tNearest = -dot(o, d) / dd;
    vec3 nearest = o + tNearest * d;
    float h2 = radius * radius - dot(nearest, nearest);
    if (h2 < 0.0)
        return false;
    float dt = sqrt(h2 / dd);
    // Which face of the box this fragment is: the largest coordinate of its point names the
    // face; a far face is one the ray leaves through.
    vec4 box4 = gl_ModelViewMatrixInverse * vec4(e, 1.0);
    vec3 b = box4.xyz / box4.w - centre;
    vec3 a = abs(b);
    float leaving = a.x >= a.y && a.x >= a.z ? b.x * d.x : (a.y >= a.z ? b.y * d.y : b.z * d.z);
    float s = -1.0; // the root: t = tNearest + s·dt
    if (leaving > 0.0)
    {
        // Where the ray enters the box (its faces at ±extent): is a near face drawn here?
        float extent = max(a.x, max(a.y, a.z));
        vec3 safe = vec3(abs(d.x) > 1e-30 ? d.x : 1e-30, abs(d.y) > 1e-30 ? d.y : 1e-30,
                         abs(d.z) > 1e-30 ? d.z : 1e-30);
        vec3 t1 = (vec3(-extent) - o) / safe;
        vec3 t2 = (vec3(extent) - o) / safe;
        vec3 lo = min(t1, t2);
        float tEnter = max(lo.x, max(lo.y, lo.z));
        if (povImpostorKept(eyeOrigin + tEnter * eyeDirection))
        {
            if (!bothSides)
                return false;
            s = 1.0;
        }
        else if (!povImpostorKept(eyeOrigin + (tNearest - dt) * eyeDirection))
        {
            s = 1.0;
        }
    }
    float t = tNearest + s * dt;
    vec3 here = eyeOrigin + t * eyeDirection;
    if (!povImpostorKept(here))
        return false;
    vec3 relative = nearest + (s * dt) * d;
    normal = relative / radius;
    point = centre + relative;
    eyePoint = vec4(here, 1.0);
    return true;
}

// Fragment stage, a camera's own pass: povImpostorHit with the ray the projection gives
// (orthographic or not, POV-Ray's handedness or OSG's), and the hit's window depth, which the
// fragment writes (the box's own depth is not the sphere's).
bool povImpostorCameraHit(bool bothSides, out vec3 point, out vec3 normal, out vec4 eyePoint,
                          out float depth)
{
    bool orthographic = gl_ProjectionMatrix[3][3] == 1.0;
    float forward = gl_ProjectionMatrix[2][2] > 0.0 ? 1.0 : -1.0;
    if (!povImpostorHit(orthographic, forward, bothSides, vec3(0.0), point, normal, eyePoint))
        return false;
    vec4 clip = gl_ProjectionMatrix * eyePoint;
    depth = 0.5 * (gl_DepthRange.diff * clip.z / clip.w + gl_DepthRange.near + gl_DepthRange.far);
    return true;
}
#else
void povImpostorNone() {}
#endif
