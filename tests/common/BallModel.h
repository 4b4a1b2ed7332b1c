// SPDX-License-Identifier: GPL-3.0-or-later
// The optimiser's known optimum, shared by its tests and its benchmark: a free ball under gravity
// launched from (0, 0, 1) with the velocity (g(0), 0, g(1)), and a Vector data target at
// t = 0.5 s where a launch at (2, 0, 3) m/s puts it (ODE's semi-implicit Euler:
// z(t) = z0 + vz t - g t (t + h) / 2). KinematicMatch scores minus the distance. A target is
// matched on the state before the step at its time, and a run ends once its time passes the
// limit, so the limit is half a step after the target: 501 steps an evaluation.
#pragma once

#include <QByteArray>

#include <cstdio>

namespace gaitsym::test {

inline QByteArray ballTemplate()
{
    const double t = 0.5, h = 1e-3;
    const double x = 2 * t, z = 1 + 3 * t - 0.5 * 9.81 * t * (t + h);
    char target[128];
    std::snprintf(target, sizeof target, "%.17g 0 %.17g", x, z);
    return QByteArray(R"(<?xml version="1.0"?>
<GAITSYMODE>
<IOCONTROL OldStyleInputs="false"/>
<GLOBAL GravityVector="0 0 -9.81" IntegrationStepSize="1e-3" ERP="0.2" CFM="1e-10"
 ContactMaxCorrectingVel="100" ContactSurfaceLayer="0.001" AllowInternalCollisions="false" BMR="0"
 TimeLimit="0.5005" MechanicalEnergyLimit="0" MetabolicEnergyLimit="0"
 DistanceTravelledBodyID="Ball" FitnessType="KinematicMatch"/>
<BODY ID="Ball" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="0 0 1" Quaternion="1 0 0 0"
 LinearVelocity="[[g(0)]] 0 [[g(1)]]" AngularVelocity="0 0 0"/>
<DATATARGET ID="Where" Type="Vector" TargetID="Ball" Intercept="0" Slope="1" TargetTimes="0.5"
 TargetValues=")") +
           target + R"("/>
</GAITSYMODE>
)";
}

// Start at (1, 1), bounds [0, 5], standard deviations 0.5 (CMA-ES's step: 0.1 of the width).
inline constexpr const char *kBallStartGenome = "-1\n2\n1 0 5 0.5\n1 0 5 0.5\n";

} // namespace gaitsym::test
