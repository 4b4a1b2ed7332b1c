// SPDX-License-Identifier: GPL-3.0-or-later
// JointFactory: the one place that maps a JOINT Type to its class.
#include "AMotorJoint.h"
#include "BallJoint.h"
#include "FixedJoint.h"
#include "FloatingHingeJoint.h"
#include "HingeJoint.h"
#include "SliderJoint.h"
#include "UniversalJoint.h"

namespace gaitsym {

std::unique_ptr<Joint> createJoint(const JointDescription &d, Body *body1, Body *body2,
                                   dWorldID world)
{
    switch (d.type) {
    case JointType::Hinge:
        return std::make_unique<HingeJoint>(d, body1, body2, world);
    case JointType::FloatingHinge:
        return std::make_unique<FloatingHingeJoint>(d, body1, body2, world);
    case JointType::Ball:
        return std::make_unique<BallJoint>(d, body1, body2, world);
    case JointType::Fixed:
        return std::make_unique<FixedJoint>(d, body1, body2, world);
    case JointType::Universal:
        return std::make_unique<UniversalJoint>(d, body1, body2, world);
    case JointType::AMotor:
        return std::make_unique<AMotorJoint>(d, body1, body2, world);
    case JointType::Slider:
        return std::make_unique<SliderJoint>(d, body1, body2, world);
    }
    return nullptr;
}

} // namespace gaitsym
