// SPDX-License-Identifier: MIT
#include "NormalMapCode.h"

namespace osgPovMaterial
{

std::string normalMapEntryPrefix(std::size_t i)
{
    return "povN" + std::to_string(i);
}

std::string normalMapDispatcher(const NormalParams& normal)
{
    using Kind = PatternParams::Kind;
    std::string code = "#version 120\nfloat povNPatternValue(vec3 p);\nfloat povNMapInput(float "
                       "raw);\nfloat povNMapValue(int i);\nvoid povNMapBlend(float v, out int i0, "
                       "out int i1, out float w);\n";
    std::string sum; // each entry once: its weight, and its tilted normal where it weighs
    for (std::size_t i = 0; i < normal.map.size() && i < NormalParams::maxMapEntries; ++i)
    {
        const std::string k = std::to_string(i);
        std::string tilted = "n";
        if (normal.map[i].tilts())
        {
            const std::string e = normalMapEntryPrefix(i);
            code += "uniform mat4 " + e + "PatternMatrix;\nuniform mat3 " + e +
                    "NormalToPattern;\nvec3 " + e + "PatternWarp(vec3 p);\nvec3 " + e +
                    "TiltedNormal(vec3 p, vec3 n);\n";
            // Into the entry's space and back, as POV-Ray's Perturb_Normal of the entry does.
            tilted = "transpose(mat3(" + e + "PatternMatrix)) * " + e + "TiltedNormal(" + e +
                     "PatternWarp((" + e + "PatternMatrix * vec4(p, 1.0)).xyz), normalize(" + e +
                     "NormalToPattern * n))";
        }
        const std::string weight =
            normal.pattern.kind == Kind::Average
                ? "povNMapValue(" + k + ")"
                : "((i0 == " + k + " ? w : 0.0) + (i1 == " + k + " ? 1.0 - w : 0.0))";
        sum += "    wk = " + weight + ";\n    if (wk != 0.0)\n        sum += wk * " + tilted +
               ";\n    total += wk;\n";
    }
    std::string pick;
    if (normal.pattern.kind == Kind::Average)
    {
        pick = "    int i0 = 0;\n    int i1 = 0;\n    float w = 1.0;\n";
    }
    else if (normal.pattern.isList())
    {
        // A list pattern's value is its cell's index: that entry alone.
        pick = "    int i0 = int(povNPatternValue(p) + 0.5);\n    int i1 = i0;\n"
               "    float w = 1.0;\n";
    }
    else
    {
        pick = "    int i0;\n    int i1;\n    float w;\n"
               "    povNMapBlend(povNMapInput(povNPatternValue(p)), i0, i1, w);\n";
    }
    code += "vec3 povNNormalMapped(vec3 p, vec3 n)\n{\n" + pick +
            "    vec3 sum = vec3(0.0);\n    float total = 0.0;\n    float wk;\n" + sum +
            "    return total != 0.0 ? sum / total : n;\n}\n";
    return code;
}

} // namespace osgPovMaterial
