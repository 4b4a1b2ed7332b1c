// SPDX-License-Identifier: GPL-3.0-or-later
// Strap: the shared length/velocity bookkeeping and force application.
#include "Strap.h"

#include "CylinderWrapStrap.h"
#include "NPointStrap.h"
#include "TwoCylinderWrapStrap.h"
#include "io/Columns.h"

#include <algorithm>

namespace gaitsym {

void Strap::calculate(double dt)
{
    const double length = computeGeometry();
    m_velocity = (dt > 0 && m_hasPrevious) ? (length - m_previousLength) / dt : 0.0;
    m_length = length;
    m_previousLength = length;
    m_hasPrevious = true;
}

void Strap::applyTension(double tension) const
{
    if (tension == 0)
        return;
    for (const auto &fp : m_forcePoints) {
        if (!fp.body)
            continue;
        const Eigen::Vector3d f = tension * fp.direction;
        dBodyAddForceAtPos(fp.body->odeBody(), f.x(), f.y(), f.z(), fp.point.x(), fp.point.y(),
                           fp.point.z());
    }
}

std::vector<Body *> Strap::bodies() const
{
    std::vector<Body *> result;
    for (const auto &fp : m_forcePoints)
        if (fp.body && std::find(result.begin(), result.end(), fp.body) == result.end())
            result.push_back(fp.body);
    return result;
}

void Strap::dumpRows(std::string &out, double time, double tension) const
{
    // One row per force point: the body, the point and the force on the body.
    std::string row;
    for (const auto &fp : m_forcePoints) {
        row.clear();
        appendNumber(row, time);
        appendText(row, fp.body ? fp.body->id() : "World");
        appendVector(row, fp.point);
        appendVector(row, tension * fp.direction);
        if (!out.empty())
            out += '\n';
        out += row;
    }
}

std::unique_ptr<Strap> createStrap(const std::string &id, const StrapDescription &d,
                                   const std::function<Body *(const std::string &)> &findBody,
                                   const CorrectionSet &corrections)
{
    auto attachment = [&](const AttachmentDescription &a) {
        return StrapAttachment{findBody(a.bodyID), a.bodyID.empty() ? a.world : a.local};
    };
    switch (d.type) {
    case StrapType::TwoPoint:
    case StrapType::ThreePoint:
    case StrapType::NPoint: {
        std::vector<StrapAttachment> points{attachment(d.origin)};
        for (const auto &v : d.viaPoints)
            points.push_back(attachment(v));
        points.push_back(attachment(d.insertion));
        return std::make_unique<NPointStrap>(id, std::move(points));
    }
    case StrapType::CylinderWrap:
        return std::make_unique<CylinderWrapStrap>(id, attachment(d.origin), attachment(d.insertion),
                                                   findBody(d.cylinderBodyID), d.cylinderPosition,
                                                   d.cylinderOrientation, d.cylinderRadius,
                                                   corrections.has(Correction::WrapReaction)
                                                       ? CylinderWrapStrap::Reaction::AtTangentPoints
                                                       : CylinderWrapStrap::Reaction::OnAxis);
    case StrapType::TwoCylinderWrap:
        return std::make_unique<TwoCylinderWrapStrap>(
            id, attachment(d.origin), attachment(d.insertion), findBody(d.cylinderBodyID),
            d.cylinderPosition, d.cylinderRadius, d.cylinder2Position, d.cylinder2Radius,
            d.cylinderOrientation);
    }
    return nullptr;
}

} // namespace gaitsym
