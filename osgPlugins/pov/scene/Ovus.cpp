// SPDX-License-Identifier: MIT
#include "Ovus.h"

#include "Polynomial.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace osgPov::scene
{

OvusProfile ovusProfile(const Ovus& ovus)
{
    const double R = ovus.bottomRadius;
    const double r = ovus.topRadius;
    OvusProfile profile;
    // The connecting circle touches the bottom sphere (centre 0, radius R) and the top one
    // (centre (0, R), radius r) from outside of both: its centre lies C − R from the first and
    // C − r from the second, which gives its height V, then its distance H across the axis.
    const double C = 2.0 * std::max(R, r);
    const double V = R > r ? 2.0 * r - R - r * r / (2.0 * R) : R - 2.0 * r + 1.5 * r * r / R;
    const double H = std::sqrt(std::max(0.0, (C - R) * (C - R) - V * V));
    profile.connectingRadius = C;
    profile.connectingCentre = glm::dvec2(-H, V);
    // Each joint lies on the line from the connecting centre through the sphere's centre.
    const glm::dvec2 bottomCentre(0.0, 0.0);
    const glm::dvec2 topCentre(0.0, R);
    profile.bottomJoint =
        profile.connectingCentre + C * glm::normalize(bottomCentre - profile.connectingCentre);
    profile.topJoint =
        profile.connectingCentre + C * glm::normalize(topCentre - profile.connectingCentre);
    return profile;
}

namespace
{

/// Squared distance in the profile plane from (h, y) to the lemon's circle centre, minus C².
double lemonOffset(const OvusProfile& profile, double h, double y)
{
    const double dh = h - profile.connectingCentre.x;
    const double dy = y - profile.connectingCentre.y;
    return dh * dh + dy * dy - profile.connectingRadius * profile.connectingRadius;
}

void sphereCrossings(const glm::dvec3& centre, double radius, const glm::dvec3& o,
                     const glm::dvec3& d, double tangentY, bool below, std::vector<OvusHit>& out)
{
    const glm::dvec3 oc = o - centre;
    double t[2];
    const int n = solveQuadratic(glm::dot(d, d), 2.0 * glm::dot(d, oc),
                                 glm::dot(oc, oc) - radius * radius, t);
    for (int i = 0; i < n; ++i)
    {
        const glm::dvec3 p = o + t[i] * d;
        if (below ? p.y < tangentY : p.y > tangentY)
        {
            out.push_back({t[i], glm::normalize(p - centre)});
        }
    }
}

/// The lemon: the spindle torus (|x|² + H² − C²)² = 4H²(x² + z²) about the connecting centre's
/// height holds both the lemon and the apple around it; a root belongs to the lemon when it is
/// nearer the lemon's circle than the apple's, between the two joints.
void lemonCrossings(const OvusProfile& profile, const glm::dvec3& o, const glm::dvec3& d,
                    std::vector<OvusHit>& out)
{
    const double H = -profile.connectingCentre.x;
    const double V = profile.connectingCentre.y;
    const double C = profile.connectingRadius;
    if (!(profile.topJoint.y > profile.bottomJoint.y))
    {
        return;
    }
    const glm::dvec3 shifted = o - glm::dvec3(0.0, V, 0.0);
    for (double t : torusCrossings(H, C, shifted, d))
    {
        const glm::dvec3 x = shifted + t * d; // relative to (0, V, 0)
        const double y = x.y + V;
        if (!(y > profile.bottomJoint.y && y < profile.topJoint.y))
        {
            continue;
        }
        const double h = std::sqrt(x.x * x.x + x.z * x.z);
        const double lemon = std::abs(lemonOffset(profile, h, y));
        const double apple = std::abs(lemonOffset(profile, -h, y));
        if (lemon > apple)
        {
            continue;
        }
        const glm::dvec3 radial = h > 0.0 ? glm::dvec3(x.x, 0.0, x.z) / h : glm::dvec3(0.0);
        const glm::dvec3 normal = radial * (h + H) + glm::dvec3(0.0, x.y, 0.0);
        out.push_back({t, glm::normalize(normal)});
    }
}

} // namespace

bool insideOvus(const Ovus& ovus, const glm::dvec3& p)
{
    const double R = ovus.bottomRadius;
    const double r = ovus.topRadius;
    if (glm::dot(p, p) < R * R)
    {
        return true;
    }
    const glm::dvec3 top = p - glm::dvec3(0.0, R, 0.0);
    if (glm::dot(top, top) < r * r)
    {
        return true;
    }
    const OvusProfile profile = ovusProfile(ovus);
    return p.y > profile.bottomJoint.y && p.y < profile.topJoint.y &&
           lemonOffset(profile, std::sqrt(p.x * p.x + p.z * p.z), p.y) < 0.0;
}

std::vector<OvusHit> ovusHits(const Ovus& ovus, const glm::dvec3& o, const glm::dvec3& d)
{
    std::vector<OvusHit> hits;
    const OvusProfile profile = ovusProfile(ovus);
    sphereCrossings(glm::dvec3(0.0), ovus.bottomRadius, o, d, profile.bottomJoint.y, true, hits);
    sphereCrossings(glm::dvec3(0.0, ovus.bottomRadius, 0.0), ovus.topRadius, o, d,
                    profile.topJoint.y, false, hits);
    lemonCrossings(profile, o, d, hits);
    std::sort(hits.begin(), hits.end(),
              [](const OvusHit& a, const OvusHit& b) { return a.t < b.t; });
    return hits;
}

} // namespace osgPov::scene
