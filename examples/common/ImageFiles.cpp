// SPDX-License-Identifier: MIT
#include "ImageFiles.h"

#include <osgDB/ReadFile>
#include <osgDB/WriteFile>

#include <cstring>

namespace osgPov::compare
{

std::optional<RgbImage> toRgbImage(const osg::Image& image)
{
    int channels = 0;
    switch (image.getPixelFormat())
    {
    case GL_LUMINANCE:
        channels = 1;
        break;
    case GL_LUMINANCE_ALPHA:
        channels = 2;
        break;
    case GL_RGB:
        channels = 3;
        break;
    case GL_RGBA:
        channels = 4;
        break;
    default:
        return std::nullopt;
    }
    const GLenum type = image.getDataType();
    if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT)
    {
        return std::nullopt;
    }
    RgbImage out{image.s(), image.t(), {}};
    out.pixels.resize(static_cast<std::size_t>(out.width) * out.height * 3);
    for (int y = 0; y < out.height; ++y)
    {
        const unsigned char* row = image.data(0, y);
        for (int x = 0; x < out.width; ++x)
        {
            for (int c = 0; c < 3; ++c)
            {
                const int source = channels < 3 ? 0 : c;
                const std::size_t index = static_cast<std::size_t>(x) * channels + source;
                unsigned value = 0;
                if (type == GL_UNSIGNED_BYTE)
                {
                    value = row[index];
                }
                else
                {
                    std::uint16_t v16 = 0;
                    std::memcpy(&v16, row + index * 2, 2);
                    value = (v16 * 255u + 32767u) / 65535u;
                }
                out.pixels[(static_cast<std::size_t>(y) * out.width + x) * 3 + c] =
                    static_cast<std::uint8_t>(value);
            }
        }
    }
    return out;
}

std::optional<RgbImage> readRgbImage(const std::string& path)
{
    osg::ref_ptr<osg::Image> image = osgDB::readRefImageFile(path);
    if (!image)
    {
        return std::nullopt;
    }
    return toRgbImage(*image);
}

bool writeRgbImage(const RgbImage& image, const std::string& path)
{
    osg::ref_ptr<osg::Image> out = new osg::Image;
    out->allocateImage(image.width, image.height, 1, GL_RGB, GL_UNSIGNED_BYTE);
    std::memcpy(out->data(), image.pixels.data(), image.pixels.size());
    return osgDB::writeImageFile(*out, path);
}

} // namespace osgPov::compare
