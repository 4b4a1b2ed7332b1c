// SPDX-License-Identifier: GPL-3.0-or-later
// ScalarDataTarget: the current value of the DataType on the target element; the error is
// actual − target.
#include "ScalarDataTarget.h"

#include "model/joints/HingeJoint.h"

namespace gaitsym {

double ScalarDataTarget::value() const
{
    const DataTargetSource &s = m_source;
    switch (m_description.dataType) {
    case DataType::XP:
    case DataType::YP:
    case DataType::ZP:
        return s.position()[int(m_description.dataType) - int(DataType::XP)];
    case DataType::Q0:
        return s.orientation().w();
    case DataType::Q1:
        return s.orientation().x();
    case DataType::Q2:
        return s.orientation().y();
    case DataType::Q3:
        return s.orientation().z();
    case DataType::XV:
    case DataType::YV:
    case DataType::ZV: {
        const Eigen::Vector3d v = s.body       ? s.body->linearVelocity()
                                  : s.reporter ? s.reporter->velocity()
                                               : Eigen::Vector3d::Zero();
        return v[int(m_description.dataType) - int(DataType::XV)];
    }
    case DataType::XRV:
    case DataType::YRV:
    case DataType::ZRV:
        return s.body ? s.body->angularVelocity()[int(m_description.dataType) - int(DataType::XRV)]
                      : 0.0;
    case DataType::Angle:
        return s.joint ? static_cast<const HingeJoint *>(s.joint)->angle() : 0.0;
    case DataType::MetabolicEnergy:
        return s.metabolicEnergy();
    case DataType::MechanicalEnergy:
        return s.mechanicalEnergy();
    }
    return 0;
}

} // namespace gaitsym
