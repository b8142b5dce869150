// SPDX-License-Identifier: MIT
#include "Math.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include <cmath>

namespace osgPov::scene
{

void Transform::append(const Transform& later)
{
    matrix = later.matrix * matrix;
    inverse = inverse * later.inverse;
}

bool Transform::isIdentity() const
{
    return matrix == glm::dmat4(1.0);
}

glm::dvec3 Transform::point(const glm::dvec3& p) const
{
    return glm::dvec3(matrix * glm::dvec4(p, 1.0));
}

glm::dvec3 Transform::direction(const glm::dvec3& d) const
{
    return glm::dvec3(matrix * glm::dvec4(d, 0.0));
}

glm::dvec3 Transform::normal(const glm::dvec3& n) const
{
    return glm::dvec3(glm::transpose(inverse) * glm::dvec4(n, 0.0));
}

Transform translation(const glm::dvec3& v)
{
    Transform t;
    t.matrix = glm::translate(glm::dmat4(1.0), v);
    t.inverse = glm::translate(glm::dmat4(1.0), -v);
    return t;
}

Transform scaling(const glm::dvec3& v)
{
    glm::dvec3 s = v;
    for (int i = 0; i < 3; ++i)
    {
        if (s[i] == 0.0)
        {
            s[i] = 1.0;
        }
    }
    Transform t;
    t.matrix = glm::scale(glm::dmat4(1.0), s);
    t.inverse = glm::scale(glm::dmat4(1.0), 1.0 / s);
    return t;
}

Transform rotation(const glm::dvec3& degrees)
{
    Transform t;
    const glm::dvec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int i = 0; i < 3; ++i)
    {
        if (degrees[i] == 0.0)
        {
            continue;
        }
        Transform r;
        const double a = glm::radians(degrees[i]);
        r.matrix = glm::rotate(glm::dmat4(1.0), a, axes[i]);
        r.inverse = glm::transpose(r.matrix); // a rotation's inverse is its transpose
        t.append(r);
    }
    return t;
}

Transform povMatrix(const std::array<double, 12>& m, bool* invertible)
{
    Transform t;
    // Each POV-Ray row becomes a GLM column: x' = a·x + d·y + g·z + j, and so on.
    t.matrix = glm::dmat4(m[0], m[1], m[2], 0.0, m[3], m[4], m[5], 0.0, m[6], m[7], m[8], 0.0, m[9],
                          m[10], m[11], 1.0);
    const double det = glm::determinant(glm::dmat3(t.matrix));
    const bool ok = std::abs(det) > 1e-300 && std::isfinite(det);
    t.inverse = ok ? glm::inverse(t.matrix) : glm::dmat4(1.0);
    if (invertible)
    {
        *invertible = ok;
    }
    return t;
}

} // namespace osgPov::scene
