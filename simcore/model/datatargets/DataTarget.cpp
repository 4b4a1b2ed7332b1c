// SPDX-License-Identifier: GPL-3.0-or-later
// DataTarget: matching at target times, scores, interpolation and the shared dump.
#include "DataTarget.h"

#include "QuaternionDataTarget.h"
#include "ScalarDataTarget.h"
#include "VectorDataTarget.h"
#include "io/Columns.h"
#include "model/joints/BallJoint.h"
#include "model/joints/HingeJoint.h"
#include "model/joints/UniversalJoint.h"

#include <algorithm>
#include <cmath>

namespace gaitsym {

Eigen::Vector3d DataTargetSource::position() const
{
    if (body)
        return body->position();
    if (geom)
        return geom->position();
    if (reporter)
        return reporter->position();
    if (joint) {
        switch (joint->type()) {
        case JointType::Hinge:
            return static_cast<const HingeJoint *>(joint)->anchor();
        case JointType::Ball:
            return static_cast<const BallJoint *>(joint)->anchor();
        case JointType::Universal:
            return static_cast<const UniversalJoint *>(joint)->anchor();
        default:
            break;
        }
    }
    return Eigen::Vector3d::Zero();
}

Eigen::Quaterniond DataTargetSource::orientation() const
{
    if (body)
        return body->orientation().normalized();
    if (geom)
        return geom->orientation().normalized();
    if (reporter)
        return reporter->orientation();
    return Eigen::Quaterniond::Identity();
}

DataTarget::DataTarget(const DataTargetDescription &description, DataTargetSource source)
    : m_description(description), m_source(std::move(source))
{
}

size_t DataTarget::width() const
{
    switch (m_description.type) {
    case DataTargetType::Scalar:
        return 1;
    case DataTargetType::Vector:
        return 3;
    case DataTargetType::Quaternion:
        break;
    }
    return 4;
}

const char *DataTarget::typeName() const
{
    switch (m_description.type) {
    case DataTargetType::Scalar:
        return "Scalar";
    case DataTargetType::Vector:
        return "Vector";
    case DataTargetType::Quaternion:
        break;
    }
    return "Quaternion";
}

std::optional<size_t> DataTarget::match(double time, double h)
{
    const auto &times = m_description.times;
    const double tolerance = 0.50000000001 * h;
    auto it = std::lower_bound(times.begin(), times.end(), time - tolerance);
    if (it == times.end() || *it > time + tolerance)
        return std::nullopt;
    const size_t k = size_t(it - times.begin());
    if (m_lastMatch && *m_lastMatch == k)
        return std::nullopt;
    m_lastMatch = k;
    return k;
}

double DataTarget::score(double error) const
{
    const double f = m_description.square ? error * error : std::abs(error);
    return m_description.intercept - m_description.slope * f;
}

std::vector<double> DataTarget::interpolated(double time) const
{
    const auto &times = m_description.times;
    const auto &values = m_description.values;
    const size_t w = width();
    auto at = [&](size_t k) {
        return std::vector<double>(values.begin() + long(k * w), values.begin() + long((k + 1) * w));
    };
    if (time <= times.front())
        return at(0);
    if (time >= times.back())
        return at(times.size() - 1);
    const size_t k = size_t(std::upper_bound(times.begin(), times.end(), time) - times.begin()) - 1;
    const double f = (time - times[k]) / (times[k + 1] - times[k]);
    std::vector<double> a = at(k), b = at(k + 1);
    if (m_description.type == DataTargetType::Quaternion) {
        // Interpolate orientations along the shorter arc.
        Eigen::Quaterniond qa(a[0], a[1], a[2], a[3]), qb(b[0], b[1], b[2], b[3]);
        const Eigen::Quaterniond q = qa.slerp(f, qb);
        return {q.w(), q.x(), q.y(), q.z()};
    }
    for (size_t c = 0; c < w; ++c)
        a[c] += (b[c] - a[c]) * f;
    return a;
}

double DataTarget::interpolatedError(double time) const
{
    const std::vector<double> target = interpolated(time);
    return error(target.data());
}

void DataTarget::dumpRow(std::string &row, double time) const
{
    // The target interpolated at this time, the current value, and their error.
    const std::vector<double> target = interpolated(time);
    appendNumber(row, time);
    for (double v : target)
        appendNumber(row, v);
    for (double v : actual())
        appendNumber(row, v);
    appendNumber(row, error(target.data()));
}

std::unique_ptr<DataTarget> createDataTarget(const DataTargetDescription &d,
                                             DataTargetSource source)
{
    switch (d.type) {
    case DataTargetType::Scalar:
        return std::make_unique<ScalarDataTarget>(d, std::move(source));
    case DataTargetType::Vector:
        return std::make_unique<VectorDataTarget>(d, std::move(source));
    case DataTargetType::Quaternion:
        break;
    }
    return std::make_unique<QuaternionDataTarget>(d, std::move(source));
}

} // namespace gaitsym
