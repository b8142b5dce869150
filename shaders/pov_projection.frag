#version 120
// osgPovMaterial projection screen pass: the pixel's rays, as POV-Ray casts them, read the scene
// rendered around the eye, and the pixel shows their mean; where no ray is cast the pixel is
// black, and a pixel that another pass draws is left alone (ProjectionCube).

uniform sampler2D povRayDirections;
uniform samplerCube povProjectionCube;
uniform int povRaysPerPixel; // layers of the directions texture, one per ray of a pixel

varying vec2 povScreen;

void main()
{
    vec3 sum = vec3(0.0);
    float traced = 0.0;
    for (int k = 0; k < 16; ++k)
    {
        if (k >= povRaysPerPixel)
        {
            break;
        }
        vec2 at = vec2(povScreen.x, (povScreen.y + float(k)) / float(povRaysPerPixel));
        vec4 ray = texture2D(povRayDirections, at);
        if (ray.a < -0.5)
        {
            discard;
        }
        if (ray.a > 0.5)
        {
            sum += textureCube(povProjectionCube, ray.xyz).rgb;
            traced += 1.0;
        }
    }
    gl_FragColor = vec4(traced > 0.0 ? sum / traced : vec3(0.0), 1.0);
}
