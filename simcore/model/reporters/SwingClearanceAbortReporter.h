// SPDX-License-Identifier: GPL-3.0-or-later
// SwingClearanceAbortReporter: aborts the run when a point moves forward too fast too close
// to the ground (a swing foot scuffing).
#pragma once

#include "PositionReporter.h"

namespace gaitsym {

class SwingClearanceAbortReporter : public PositionReporter {
public:
    using PositionReporter::PositionReporter;

    double height() const { return position()[m_description.upAxis]; }
    // The forward speed: along DirectionAxis when given, else perpendicular to the up axis.
    double speed() const;
    std::optional<std::string> abortReason() const override;
    std::string dumpHeader() const override;
    void dumpRow(std::string &row, double time) const override;
};

} // namespace gaitsym
