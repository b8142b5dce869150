#version 120
// osgShadowExt caster stages' distance (pov_shadow_caster.frag, pov_shadow_transmit.frag): what a
// map stores is the distance from the light sample less the map's reach. The sample lies at eye
// (0, 0, reach) (ShadowTiles.h): eye coordinates stay small near the casters, and the radial
// distance is taken as (|e|² − 2·reach·e.z) / (|e − sample| + reach), which subtracts no large
// numbers; along the axis it is −e.z. pov_shadow.frag computes the same from world positions.

float povCasterDistance(vec3 eye, bool orthographic, float reach)
{
    if (orthographic)
        return -eye.z;
    return (dot(eye, eye) - 2.0 * reach * eye.z) / (length(eye - vec3(0.0, 0.0, reach)) + reach);
}
