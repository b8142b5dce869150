// SPDX-License-Identifier: MIT
#include "PigmentMapCode.h"

namespace osgPovMaterial
{

std::string pigmentMapDispatcher(const PatternParams& pattern, const std::string& prefix)
{
    const std::string& p = prefix;
    std::string declarations = "#version 120\nvoid " + p +
                               "MapEntry(int i, out vec3 rgb, out vec2 ft);\nfloat " + p +
                               "MapValue(int i);\n";
    std::string blend;   // the patterned entries among i0 and i1
    std::string average; // every entry
    std::string patterned = "false";
    for (std::size_t i = 0; i < pattern.pigmentMap.size(); ++i)
    {
        const std::string k = std::to_string(i);
        if (pattern.pigmentMap[i].kind == PatternParams::Kind::None)
        {
            average += "    " + p + "MapEntry(" + k + ", c, f);\n";
        }
        else
        {
            const std::string e = p + "P" + k;
            declarations += "uniform mat4 " + e + "PatternMatrix;\nvoid " + e +
                            "PatternPigmentAt(vec3 p, out vec3 rgb, out vec2 ft);\n";
            const std::string at =
                e + "PatternPigmentAt((" + e + "PatternMatrix * vec4(p, 1.0)).xyz, c, f);\n";
            blend += "    w = (i0 == " + k + " ? w0 : 0.0) + (i1 == " + k +
                     " ? w1 : 0.0);\n    if (w > 0.0)\n    {\n        " + at +
                     "        rgb += c * w;\n        ft += f * w;\n    }\n";
            average += "    " + at;
            patterned += " || i == " + k;
        }
        average += "    w = " + p + "MapValue(" + k +
                   ");\n    rgb += c * w;\n    ft += f * w;\n    total += w;\n";
    }
    // A solid entry among i0 and i1 adds the map's own colour.
    const auto solid = [&](const std::string& i, const std::string& w)
    {
        return "    if (!" + p + "MapEntryPatterned(" + i + "))\n    {\n        " + p +
               "MapEntry(" + i + ", c, f);\n        rgb += c * " + w + ";\n        ft += f * " + w +
               ";\n    }\n";
    };
    std::string code = declarations;
    code += "bool " + p + "MapEntryPatterned(int i)\n{\n    return " + patterned + ";\n}\n";
    code += "void " + p +
            "PigmentMapBlend(int i0, float w0, int i1, float w1, vec3 p, out vec3 rgb, out vec2 "
            "ft)\n{\n    rgb = vec3(0.0);\n    ft = vec2(0.0);\n    vec3 c;\n    vec2 f;\n"
            "    float w;\n" +
            blend + solid("i0", "w0") + solid("i1", "w1") + "}\n";
    if (pattern.kind == PatternParams::Kind::Average)
    {
        code += "void " + p +
                "PigmentMapAverage(vec3 p, out vec3 rgb, out vec2 ft)\n{\n    rgb = vec3(0.0);\n"
                "    ft = vec2(0.0);\n    vec3 c;\n    vec2 f;\n    float w;\n"
                "    float total = 0.0;\n" +
                average +
                "    if (total != 0.0)\n    {\n        rgb /= total;\n        ft /= total;\n"
                "    }\n}\n";
    }
    return code;
}

} // namespace osgPovMaterial
