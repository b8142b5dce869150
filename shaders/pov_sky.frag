#version 120
// osgPovMaterial sky: the sky_sphere's pigment at the ray's unit direction, composed in
// POV-Ray 3.7's way over the background: P.rgb · (1 − f − t) · emission + background · (P.rgb·f + t)
// (pov-model.md §8). The sky is not lit.
#pragma import_defines(POV_PATTERN)

uniform mat4 osg_ViewMatrixInverse;
uniform vec3 povPigment;
uniform vec2 povFilterTransmit;
uniform vec3 povSkyEmission;
uniform vec3 povSkyBackground; // linear, composed over black

varying vec4 povSkyPoint;

vec3 povEncodeOutput(vec3 c);
#ifdef POV_PATTERN
// Unit world direction, taken as a point through the inverse sky and pigment transforms.
uniform mat4 povPatternMatrix;
void povPatternPigmentAt(vec3 p, out vec3 rgb, out vec2 ft);
#endif

void main()
{
    vec3 rgb = povPigment;
    vec2 ft = povFilterTransmit;
#ifdef POV_PATTERN
    vec3 direction;
    if (gl_ProjectionMatrix[3][3] == 1.0)
    {
        // Orthographic: every ray runs along the view direction.
        float forward = gl_ProjectionMatrix[2][2] > 0.0 ? 1.0 : -1.0;
        direction = mat3(osg_ViewMatrixInverse) * vec3(0.0, 0.0, forward);
    }
    else
    {
        vec3 eye = osg_ViewMatrixInverse[3].xyz;
        direction = (povSkyPoint.xyz - eye * povSkyPoint.w) * sign(povSkyPoint.w);
    }
    povPatternPigmentAt((povPatternMatrix * vec4(normalize(direction), 1.0)).xyz, rgb, ft);
#endif
    vec3 transmitted = rgb * ft.x + vec3(ft.y);
    vec3 c = rgb * (1.0 - ft.x - ft.y) * povSkyEmission + povSkyBackground * transmitted;
    gl_FragColor = vec4(povEncodeOutput(c), 1.0);
}
