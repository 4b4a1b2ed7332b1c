// SPDX-License-Identifier: GPL-3.0-or-later
// SanityCheck: the left/right symmetry check. Each left quantity is mirrored by Mirror.h (the
// reflection the window's Mirror command writes with) and compared with the right one: points
// and inertia tensors directly, directions up to sign, orientations as rotation matrices, hinge
// stops in either of the two forms a mirrored hinge can take, scalars as they are.
#include "SanityCheck.h"

#include "Mirror.h"
#include "StringGrammar.h"

#include <cmath>
#include <map>

namespace gaitsym {

namespace {

std::string formatValues(const std::vector<double> &values)
{
    std::string s;
    for (size_t i = 0; i < values.size(); ++i)
        s += (i ? " " : "") + formatNumber(values[i]);
    return s;
}

std::vector<double> values(const Eigen::Vector3d &v)
{
    return {v.x(), v.y(), v.z()};
}
std::vector<double> values(const Eigen::Quaterniond &q)
{
    return {q.w(), q.x(), q.y(), q.z()};
}
std::vector<double> values(const Eigen::Matrix3d &I)
{
    return {I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)};
}

struct Pose {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

class SymmetryChecker {
public:
    SymmetryChecker(ModelDescription &model, double tolerance)
        : m_model(model), m_left(model.sanityCheckLeft), m_right(model.sanityCheckRight),
          m_tolerance(tolerance),
          m_mirror(Mirror::fromAxisName(model.sanityCheckAxis).value_or(Mirror(1))),
          m_axisName(1, m_mirror.axisName())
    {
    }

    void run()
    {
        checkAll(m_model.bodies, "BODY", [this](const auto &l, const auto &r) { bodies(l, r); });
        checkAll(m_model.joints, "JOINT", [this](const auto &l, const auto &r) { joints(l, r); });
        checkAll(m_model.geoms, "GEOM", [this](const auto &l, const auto &r) { geoms(l, r); });
        checkAll(m_model.muscles, "MUSCLE",
                 [this](const auto &l, const auto &r) { muscles(l, r); });
    }

private:
    // The name with every Left replaced by Right and every Right by Left.
    std::string mirrorName(const std::string &name) const
    {
        return gaitsym::mirrorName(name, m_left, m_right);
    }

    // Calls compare(left, right) for every element whose ID contains Left and whose mirrored
    // ID names another element of the same kind.
    template <typename T, typename F>
    void checkAll(const std::vector<T> &elements, const char *kind, F compare)
    {
        std::map<std::string, const T *> byId;
        for (const auto &e : elements)
            byId[e.id] = &e;
        for (const auto &e : elements) {
            if (e.id.find(m_left) == std::string::npos)
                continue;
            auto it = byId.find(mirrorName(e.id));
            if (it == byId.end() || it->second == &e)
                continue;
            m_kind = kind;
            m_leftId = e.id;
            m_rightId = it->second->id;
            m_leftLocation = e.location;
            m_rightLine = it->second->location.line;
            compare(e, *it->second);
        }
    }

    void warn(const std::string &attribute, const std::string &quantity,
              const std::string &leftValue, const std::string &rightValue, double difference)
    {
        m_model.diagnostics.warning(m_leftLocation, m_kind, m_leftId, attribute,
                                    "left/right mismatch with " + m_kind + " \"" + m_rightId +
                                        "\" (line " + std::to_string(m_rightLine) +
                                        ") mirrored across " + m_axisName + ": " + quantity + " " +
                                        leftValue + " (" + m_leftId + ") and " + rightValue + " (" +
                                        m_rightId + ") differ by " + formatNumber(difference) +
                                        " (tolerance " + formatNumber(m_tolerance) + ")");
    }

    void warnText(const std::string &attribute, const std::string &quantity,
                  const std::string &leftValue, const std::string &rightValue,
                  const std::string &expected)
    {
        m_model.diagnostics.warning(m_leftLocation, m_kind, m_leftId, attribute,
                                    "left/right mismatch with " + m_kind + " \"" + m_rightId +
                                        "\" (line " + std::to_string(m_rightLine) +
                                        "): " + quantity + " is \"" + leftValue + "\" here and \"" +
                                        rightValue + "\" there (expected \"" + expected + "\")");
    }

    bool exceeds(double difference) const
    {
        return !(difference <= m_tolerance); // NaN counts as a mismatch
    }

    void scalar(const std::string &attribute, const std::string &quantity, double l, double r)
    {
        // Infinite stops and limits compare equal when they are the same infinity.
        const double d = (l == r) ? 0.0 : std::abs(l - r);
        if (exceeds(d))
            warn(attribute, quantity, formatNumber(l), formatNumber(r), d);
    }

    void point(const std::string &attribute, const std::string &quantity, const Eigen::Vector3d &l,
               const Eigen::Vector3d &r)
    {
        const double d = (r - m_mirror.point(l)).cwiseAbs().maxCoeff();
        if (exceeds(d))
            warn(attribute, quantity + " (world, " + m_axisName + " negated)",
                 formatValues(values(l)), formatValues(values(r)), d);
    }

    // Directions are compared up to sign (an axis may be given either way round). Returns
    // true when the right one points the same way as the mirrored left one.
    bool direction(const std::string &attribute, const std::string &quantity,
                   const Eigen::Vector3d &l, const Eigen::Vector3d &r)
    {
        const Eigen::Vector3d m = m_mirror.point(l);
        const double same = (r - m).cwiseAbs().maxCoeff();
        const double opposite = (r + m).cwiseAbs().maxCoeff();
        const double d = std::min(same, opposite);
        if (exceeds(d))
            warn(attribute, quantity + " (world, " + m_axisName + " negated, either sign)",
                 formatValues(values(l)), formatValues(values(r)), d);
        return same <= opposite;
    }

    void orientation(const std::string &attribute, const Eigen::Quaterniond &l,
                     const Eigen::Quaterniond &r)
    {
        const Eigen::Matrix3d mirrored = m_mirror.orientation(l.normalized()).toRotationMatrix();
        const double d = (r.normalized().toRotationMatrix() - mirrored).cwiseAbs().maxCoeff();
        if (exceeds(d))
            warn(attribute, "orientation (w x y z; mirrored rotation matrices compared)",
                 formatValues(values(l)), formatValues(values(r)), d);
    }

    void inertia(const Eigen::Matrix3d &l, const Eigen::Matrix3d &r)
    {
        const double d = (r - m_mirror.inertia(l)).cwiseAbs().maxCoeff();
        if (exceeds(d))
            warn("MOI",
                 "inertia tensor (I11 I22 I33 I12 I13 I23; products with " + m_axisName +
                     " negated)",
                 formatValues(values(l)), formatValues(values(r)), d);
    }

    // A reference to another element must name the mirror of what the left one names.
    void reference(const std::string &attribute, const std::string &l, const std::string &r)
    {
        const std::string expected = mirrorName(l);
        if (r != expected)
            warnText(attribute, attribute, l.empty() ? "World" : l, r.empty() ? "World" : r,
                     expected.empty() ? "World" : expected);
    }

    Pose bodyPose(const std::string &bodyID) const
    {
        Pose pose;
        if (const BodyDescription *b = m_model.findBody(bodyID)) {
            pose.position = b->position;
            pose.orientation = b->orientation;
        }
        return pose;
    }

    void bodies(const BodyDescription &l, const BodyDescription &r)
    {
        scalar("Mass", "mass", l.mass, r.mass);
        inertia(l.inertia, r.inertia);
        point("Position", "centre of mass", l.position, r.position);
        orientation("Quaternion", l.orientation, r.orientation);
    }

    void joints(const JointDescription &l, const JointDescription &r)
    {
        if (l.type != r.type) {
            warnText("Type", "the joint type", l.typeName, r.typeName, l.typeName);
            return;
        }
        reference("Body1ID", l.body1ID, r.body1ID);
        reference("Body2ID", l.body2ID, r.body2ID);
        switch (l.type) {
        case JointType::Hinge: {
            point("HingeAnchor", "anchor", l.anchor, r.anchor);
            const bool sameWay = direction("HingeAxis", "axis", l.axis, r.axis);
            // A mirrored rotation turns the other way about the mirrored axis, so the stops
            // swap and change sign unless the right axis was given the other way round.
            if (sameWay) {
                const auto [lo, hi] = m_mirror.stops(l.loStop, l.hiStop);
                scalar("ParamLoStop", "low stop, mirrored (minus the left high stop)", lo,
                       r.loStop);
                scalar("ParamHiStop", "high stop, mirrored (minus the left low stop)", hi,
                       r.hiStop);
            } else {
                scalar("ParamLoStop", "low stop", l.loStop, r.loStop);
                scalar("ParamHiStop", "high stop", l.hiStop, r.hiStop);
            }
            break;
        }
        case JointType::FloatingHinge:
            direction("FloatingHingeAxis", "axis", l.axis, r.axis);
            break;
        case JointType::Ball:
            point("BallAnchor", "anchor", l.anchor, r.anchor);
            break;
        case JointType::Universal:
            point("UniversalAnchor", "anchor", l.anchor, r.anchor);
            direction("UniversalAxis1", "first axis", l.axis, r.axis);
            direction("UniversalAxis2", "second axis", l.axis2, r.axis2);
            break;
        case JointType::Slider:
            direction("SliderAxis", "axis", l.axis, r.axis);
            break;
        case JointType::AMotor:
            direction("Axis", "axis", l.axis, r.axis);
            break;
        case JointType::Fixed:
            break;
        }
    }

    void geoms(const GeomDescription &l, const GeomDescription &r)
    {
        if (l.type != r.type) {
            warnText("Type", "the geom type", geomTypeName(l.type), geomTypeName(r.type),
                     geomTypeName(l.type));
            return;
        }
        reference("BodyID", l.bodyID, r.bodyID);
        const Pose lb = bodyPose(l.bodyID), rb = bodyPose(r.bodyID);
        point("Position", "centre", lb.position + lb.orientation * l.offset,
              rb.position + rb.orientation * r.offset);
        const Eigen::Quaterniond lq = lb.orientation * l.offsetOrientation;
        const Eigen::Quaterniond rq = rb.orientation * r.offsetOrientation;
        // Each shape is compared only in what its symmetry leaves visible.
        if (l.type == GeomType::CappedCylinder) {
            direction("Quaternion", "cylinder axis", lq * Eigen::Vector3d::UnitZ(),
                      rq * Eigen::Vector3d::UnitZ());
            scalar("Radius", "radius", l.radius, r.radius);
            scalar("Length", "length", l.length, r.length);
        } else if (l.type == GeomType::Box) {
            const char *names[] = {"box X axis", "box Y axis", "box Z axis"};
            for (int i = 0; i < 3; ++i)
                direction("Quaternion", names[i], lq * Eigen::Vector3d::Unit(i),
                          rq * Eigen::Vector3d::Unit(i));
            // Lengths, not coordinates: compared as they are (point() mirrors, so mirror first).
            point("Dimensions", "dimensions", m_mirror.point(l.dimensions), r.dimensions);
        } else {
            scalar("Radius", "radius", l.radius, r.radius);
        }
    }

    static std::string geomTypeName(GeomType t)
    {
        return t == GeomType::Sphere ? "Sphere" : t == GeomType::Box ? "Box" : "CappedCylinder";
    }

    void attachment(const std::string &attribute, const AttachmentDescription &l,
                    const AttachmentDescription &r)
    {
        reference(attribute + " body", l.bodyID, r.bodyID);
        point(attribute,
              attribute == "Origin"      ? "origin"
              : attribute == "Insertion" ? "insertion"
                                         : "via point",
              l.world, r.world);
    }

    void muscles(const MuscleDescription &l, const MuscleDescription &r)
    {
        if (l.type != r.type)
            warnText("Type", "the muscle type", l.typeName, r.typeName, l.typeName);
        const StrapDescription &ls = l.strap, &rs = r.strap;
        if (ls.type != rs.type || ls.viaPoints.size() != rs.viaPoints.size()) {
            m_model.diagnostics.warning(m_leftLocation, m_kind, m_leftId, "Strap",
                                        "left/right mismatch with MUSCLE \"" + m_rightId +
                                            "\" (line " + std::to_string(m_rightLine) +
                                            "): the strap types or via-point counts differ");
            return;
        }
        attachment("Origin", ls.origin, rs.origin);
        attachment("Insertion", ls.insertion, rs.insertion);
        for (size_t i = 0; i < ls.viaPoints.size(); ++i)
            attachment(ls.type == StrapType::ThreePoint ? "MidPoint"
                                                        : "ViaPoint" + std::to_string(i),
                       ls.viaPoints[i], rs.viaPoints[i]);
        if (ls.type == StrapType::CylinderWrap || ls.type == StrapType::TwoCylinderWrap) {
            const bool two = ls.type == StrapType::TwoCylinderWrap;
            reference("CylinderBodyID", ls.cylinderBodyID, rs.cylinderBodyID);
            const Pose lb = bodyPose(ls.cylinderBodyID), rb = bodyPose(rs.cylinderBodyID);
            point(two ? "Cylinder1Position" : "CylinderPosition", "cylinder centre",
                  lb.position + lb.orientation * ls.cylinderPosition,
                  rb.position + rb.orientation * rs.cylinderPosition);
            scalar(two ? "Cylinder1Radius" : "CylinderRadius", "cylinder radius", ls.cylinderRadius,
                   rs.cylinderRadius);
            if (two) {
                point("Cylinder2Position", "second cylinder centre",
                      lb.position + lb.orientation * ls.cylinder2Position,
                      rb.position + rb.orientation * rs.cylinder2Position);
                scalar("Cylinder2Radius", "second cylinder radius", ls.cylinder2Radius,
                       rs.cylinder2Radius);
            }
            direction("CylinderQuaternion", "cylinder axis",
                      lb.orientation * (ls.cylinderOrientation * Eigen::Vector3d::UnitZ()),
                      rb.orientation * (rs.cylinderOrientation * Eigen::Vector3d::UnitZ()));
        }
        // The muscle's own parameters are plain numbers: equal on both sides.
        const struct {
            const char *attribute;
            double MuscleDescription::*field;
        } parameters[] = {
            {"PCA", &MuscleDescription::pca},
            {"FibreLength", &MuscleDescription::fibreLength},
            {"TendonLength", &MuscleDescription::tendonLength},
            {"ForcePerUnitArea", &MuscleDescription::forcePerUnitArea},
            {"VMaxFactor", &MuscleDescription::vMaxFactor},
            {"ActivationK", &MuscleDescription::activationK},
            {"SerialStrainAtFmax", &MuscleDescription::serialStrainAtFmax},
            {"ParallelStrainAtFmax", &MuscleDescription::parallelStrainAtFmax},
            {"SerialStrainRateAtFmax", &MuscleDescription::serialStrainRateAtFmax},
            {"ParallelStrainRateAtFmax", &MuscleDescription::parallelStrainRateAtFmax},
            {"Width", &MuscleDescription::width},
            {"FastTwitchProportion", &MuscleDescription::fastTwitchProportion},
            {"MuscleDensity", &MuscleDescription::muscleDensity},
            {"UnloadedLength", &MuscleDescription::unloadedLength},
            {"SpringConstant", &MuscleDescription::springConstant},
            {"Area", &MuscleDescription::area},
            {"Damping", &MuscleDescription::damping},
        };
        for (const auto &p : parameters)
            scalar(p.attribute, p.attribute, l.*p.field, r.*p.field);
    }

    ModelDescription &m_model;
    std::string m_left, m_right;
    double m_tolerance;
    Mirror m_mirror;
    std::string m_axisName;
    // The pair being compared.
    std::string m_kind, m_leftId, m_rightId;
    SourceLocation m_leftLocation;
    int m_rightLine = 0;
};

} // namespace

void checkLeftRightSymmetry(ModelDescription &model, double tolerance)
{
    if (model.sanityCheckLeft.empty() || model.sanityCheckRight.empty() ||
        model.sanityCheckLeft == model.sanityCheckRight)
        return;
    SymmetryChecker(model, tolerance).run();
}

} // namespace gaitsym
