// SPDX-License-Identifier: GPL-3.0-or-later
// NPointStrap: a straight-segment path from the origin through via points to the insertion, as
// a rope over frictionless pulleys (TwoPoint has no via points, ThreePoint one).
#pragma once

#include "Strap.h"

namespace gaitsym {

class NPointStrap : public Strap {
public:
    NPointStrap(std::string id, std::vector<StrapAttachment> points);

protected:
    double computeGeometry() override;

private:
    std::vector<StrapAttachment> m_points; // origin, via points..., insertion
};

} // namespace gaitsym
