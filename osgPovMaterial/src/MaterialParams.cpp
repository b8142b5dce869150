// SPDX-License-Identifier: MIT
#include <osgPovMaterial/MaterialParams>

#include <tuple>

namespace osgPovMaterial
{

namespace
{
auto tie(const MaterialParams& p)
{
    return std::tie(p.pigment, p.filter, p.transmit, p.ambient, p.emission, p.diffuse,
                    p.backDiffuse, p.brilliance, p.phong, p.phongSize, p.specular,
                    p.specularExponent, p.metallic, p.doubleIlluminate);
}
} // namespace

bool MaterialParams::operator<(const MaterialParams& o) const
{
    return tie(*this) < tie(o);
}

} // namespace osgPovMaterial
