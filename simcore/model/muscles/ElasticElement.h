// SPDX-License-Identifier: GPL-3.0-or-later
// ElasticElement: the Linear and Square spring laws of GaitSym's series and parallel elastic
// elements, with the stiffness that gives the maximum isometric force at a given strain.
#pragma once

#include "config/ModelDescription.h"

namespace gaitsym {

struct ElasticElement {
    StrainModel model = StrainModel::Linear;
    double slackLength = 0;
    double stiffness = 0; // N/m (Linear) or N/m² (Square)

    // Stiffness such that the force is fmax at strainAtFmax of the slack length:
    // Linear F = k·x, k = Fmax/(ε·L); Square F = k·x², k = Fmax/(ε·L)².
    static double stiffnessFor(StrainModel model, double fmax, double strainAtFmax, double length) {
        const double extensionAtFmax = strainAtFmax * length;
        return model == StrainModel::Linear ? fmax / extensionAtFmax
                                            : fmax / (extensionAtFmax * extensionAtFmax);
    }
    // Force at an extension beyond the slack length (none when slack).
    double forceAtExtension(double extension) const {
        if (extension <= 0)
            return 0;
        return model == StrainModel::Linear ? stiffness * extension
                                            : stiffness * extension * extension;
    }
    double force(double length) const { return forceAtExtension(length - slackLength); }
    // Stored energy: ½·k·x² (Linear) or ⅓·k·x³ (Square).
    double energy(double length) const {
        const double x = length - slackLength;
        if (x <= 0)
            return 0;
        return model == StrainModel::Linear ? 0.5 * stiffness * x * x : stiffness * x * x * x / 3;
    }
};

} // namespace gaitsym
