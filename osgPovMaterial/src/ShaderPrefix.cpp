// SPDX-License-Identifier: MIT
#include "ShaderPrefix.h"

#include "ShaderSources.h"

#include <cctype>

namespace osgPovMaterial
{

namespace
{

std::string replaceAll(const std::string& text, const std::string& from, const std::string& to)
{
    std::string out;
    out.reserve(text.size() + text.size() / 8);
    std::size_t start = 0;
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, start))
    {
        out.append(text, start, at - start).append(to);
        start = at + from.size();
    }
    return out.append(text, start, std::string::npos);
}

std::string upper(std::string text)
{
    for (char& c : text)
    {
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
    return text;
}

} // namespace

std::string withPrefix(const std::string& source, const std::string& prefix)
{
    return replaceAll(replaceAll(source, "pov", prefix), "POV_", upper(prefix) + "_");
}

std::string defineWithPrefix(const std::string& define, const std::string& prefix)
{
    return replaceAll(define, "POV_", upper(prefix) + "_");
}

osg::ref_ptr<osg::Shader> fogNoiseShader()
{
    return new osg::Shader(osg::Shader::FRAGMENT, withPrefix(shaders::pov_pattern_frag, "povF"));
}

} // namespace osgPovMaterial
