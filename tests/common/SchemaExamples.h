// SPDX-License-Identifier: GPL-3.0-or-later
// SchemaExamples: the elements that the attribute schema's example values name (config/
// AttributeSchema.cpp), for tests that write an element from those examples.
#pragma once

namespace gaitsym::test {

// Bodies, a muscle and a data target for the element under test to refer to (the names the
// schema's examples use), after IOCONTROL and GLOBAL.
inline const char *const kSchemaExamplePrelude = R"xml(<BODY ID="Thigh" Density="-1" Mass="5" MOI="0.1 0.1 0.02 0 0 0"
 Position="0 0 1" Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<BODY ID="Shank" Density="-1" Mass="3" MOI="0.05 0.05 0.01 0 0 0"
 Position="0 0 0.5" Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<MUSCLE ID="Muscle1" Type="MinettiAlexander" Strap="TwoPoint" OriginBodyID="Thigh"
 Origin="Thigh 0.05 0 0.1" InsertionBodyID="Shank" Insertion="Shank 0.05 0 -0.1" PCA="0.001"
 FibreLength="0.1" ForcePerUnitArea="300000" VMaxFactor="8.4" ActivationK="0.17"/>
<DATATARGET ID="DataTarget1" Type="Scalar" DataType="XP" Target="Thigh" TargetTimes="0 1"
 TargetValues="0 0.1"/>
)xml";

} // namespace gaitsym::test
