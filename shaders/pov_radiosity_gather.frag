#version 120
// osgPovMaterial radiosity gather (RadiosityGather): one texel of an irradiance cube. POV-Ray
// averages the colours its radiosity rays bring back from a cosine-weighted hemisphere around
// the normal (pov-model.md §1.3); that mean is the irradiance over π, summed here over every
// texel of the scene cube seen from the gathering point, each weighted by its solid angle.

uniform samplerCube povGatherSource;
// This face's texel frame: the texel at (s, t) lies along axis + (2s − 1)·S + (2t − 1)·T.
uniform vec3 povGatherAxis;
uniform vec3 povGatherS;
uniform vec3 povGatherT;
uniform float povGatherScale; // brightness / π
uniform float povGatherGray;  // gray_threshold
varying vec2 povScreen;

// RadiosityGather::sceneFaceSize.
#define POV_GATHER_SIZE 32

void main()
{
    vec2 st = 2.0 * povScreen - 1.0;
    vec3 N = normalize(povGatherAxis + st.x * povGatherS + st.y * povGatherT);
    // GL's face frames (OpenGL 4.6 Table 8.19): axis, axis × up and up of CubeFaces.h's table.
    // Any frame of a face would do here: every texel centre is read once.
    vec3 axes[6];
    vec3 sAxes[6];
    vec3 tAxes[6];
    axes[0] = vec3(1.0, 0.0, 0.0);  sAxes[0] = vec3(0.0, 0.0, -1.0); tAxes[0] = vec3(0.0, -1.0, 0.0);
    axes[1] = vec3(-1.0, 0.0, 0.0); sAxes[1] = vec3(0.0, 0.0, 1.0);  tAxes[1] = vec3(0.0, -1.0, 0.0);
    axes[2] = vec3(0.0, 1.0, 0.0);  sAxes[2] = vec3(1.0, 0.0, 0.0);  tAxes[2] = vec3(0.0, 0.0, 1.0);
    axes[3] = vec3(0.0, -1.0, 0.0); sAxes[3] = vec3(1.0, 0.0, 0.0);  tAxes[3] = vec3(0.0, 0.0, -1.0);
    axes[4] = vec3(0.0, 0.0, 1.0);  sAxes[4] = vec3(1.0, 0.0, 0.0);  tAxes[4] = vec3(0.0, -1.0, 0.0);
    axes[5] = vec3(0.0, 0.0, -1.0); sAxes[5] = vec3(-1.0, 0.0, 0.0); tAxes[5] = vec3(0.0, -1.0, 0.0);
    float step = 2.0 / float(POV_GATHER_SIZE);
    vec3 sum = vec3(0.0);
    for (int k = 0; k < 6; ++k)
    {
        // A face wholly behind the normal adds nothing.
        if (dot(N, axes[k]) + abs(dot(N, sAxes[k])) + abs(dot(N, tAxes[k])) <= 0.0)
            continue;
        for (int j = 0; j < POV_GATHER_SIZE; ++j)
        {
            for (int i = 0; i < POV_GATHER_SIZE; ++i)
            {
                vec2 ab = (vec2(float(i), float(j)) + 0.5) * step - 1.0;
                vec3 w = axes[k] + ab.x * sAxes[k] + ab.y * tAxes[k];
                float r2 = dot(w, w);
                float c = dot(N, w);
                if (c > 0.0)
                {
                    // cosθ = c / |w|, solid angle step² / |w|³.
                    sum += textureCube(povGatherSource, w).rgb * (c / (r2 * r2));
                }
            }
        }
    }
    vec3 gathered = sum * (step * step * povGatherScale);
    float gray = dot(gathered, vec3(0.297, 0.589, 0.114));
    gl_FragColor = vec4(mix(gathered, vec3(gray), povGatherGray), 1.0);
}
