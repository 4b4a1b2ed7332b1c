// SPDX-License-Identifier: GPL-3.0-or-later
// ModelStateAttributes: a body's place and mass as a model-state file writes them.
#include "ModelStateAttributes.h"

namespace gaitsym {

NamedValues explicitMassAttributes(const BodyDescription &body, NumberText number)
{
    const Eigen::Matrix3d &I = body.inertia;
    NamedValues values = {{"Mass", number(body.mass)},
                          {"MOI", number(I(0, 0)) + " " + number(I(1, 1)) + " " + number(I(2, 2)) +
                                      " " + number(I(0, 1)) + " " + number(I(0, 2)) + " " +
                                      number(I(1, 2))},
                          {"Density", "-1"}};
    if (body.density > 0)
        values.emplace_back("Offset", number(body.offset.x()) + " " + number(body.offset.y()) +
                                          " " + number(body.offset.z()));
    return values;
}

std::string worldPositionText(const Eigen::Vector3d &p, NumberText number)
{
    return "World " + number(p.x()) + " " + number(p.y()) + " " + number(p.z());
}

std::string worldQuaternionText(const Eigen::Quaterniond &q, NumberText number)
{
    return "World " + number(q.w()) + " " + number(q.x()) + " " + number(q.y()) + " " +
           number(q.z());
}

} // namespace gaitsym
