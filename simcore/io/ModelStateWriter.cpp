// SPDX-License-Identifier: GPL-3.0-or-later
// ModelStateWriter: writes the running model's current state as a model file that loads again
// (behaviour notes 4.3): the original elements in document order with poses, velocities, joint
// references and attachment offsets replaced. Written to a temporary file and renamed.
#include "ModelStateAttributes.h"
#include "config/StringGrammar.h"
#include "model/joints/AMotorJoint.h"
#include "model/joints/BallJoint.h"
#include "model/joints/FloatingHingeJoint.h"
#include "model/joints/HingeJoint.h"
#include "model/joints/SliderJoint.h"
#include "model/joints/UniversalJoint.h"
#include "sim/Simulation.h"

#include <QSaveFile>
#include <QXmlStreamWriter>

#include <cmath>
#include <map>
#include <set>

namespace gaitsym {

namespace {

using AttributeList = std::vector<std::pair<std::string, std::string>>;

void setAttribute(AttributeList &list, const std::string &name, const std::string &value)
{
    for (auto &[n, v] : list)
        if (iequals(n, name)) {
            n = name;
            v = value;
            return;
        }
    list.emplace_back(name, value);
}

void removeAttribute(AttributeList &list, const std::string &name)
{
    std::erase_if(list, [&](const auto &a) { return iequals(a.first, name); });
}

std::string num(double v) { return formatNumberExp(v); }

std::string vec(const Eigen::Vector3d &v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

std::string quat(const Eigen::Quaterniond &q)
{
    return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

// "w x y z" as an angle-axis string in degrees, as GaitSym 2014 writes relative orientations.
std::string angleAxisDegrees(Eigen::Quaterniond q)
{
    q.normalize();
    if (q.w() < 0)
        q.coeffs() *= -1;
    Eigen::AngleAxisd aa(q);
    Eigen::Vector3d axis = aa.angle() == 0 ? Eigen::Vector3d::UnitX() : aa.axis();
    return num(aa.angle() * 180.0 / M_PI) + "d " + vec(axis);
}

// "BodyID x y z" for a world point given in body's frame, or "World x y z".
std::string pointIn(const Body *body, const Eigen::Vector3d &world)
{
    if (!body)
        return "World " + vec(world);
    return body->id() + " " + vec(body->pointToLocal(world));
}

std::string directionIn(const Body *body, const Eigen::Vector3d &world)
{
    if (!body)
        return "World " + vec(world);
    return body->id() + " " + vec(body->orientation().conjugate() * world);
}

} // namespace

bool Simulation::writeModelState(const std::string &path, ModelStateForm form, bool mungeRotation,
                                 std::string &message) const
{
    QByteArray bytes;
    QXmlStreamWriter xml(&bytes);
    xml.setAutoFormatting(true);
    xml.writeStartDocument();
    xml.writeStartElement("GAITSYMODE");
    xml.writeStartElement("STATE");
    xml.writeAttribute("SimulationTime", QString::fromStdString(num(m_time)));
    xml.writeEndElement();
    xml.writeStartElement("IOCONTROL");
    xml.writeAttribute("OldStyleInputs", "false");
    if (!m_description.sanityCheckLeft.empty()) {
        xml.writeAttribute("SanityCheckLeft", QString::fromStdString(m_description.sanityCheckLeft));
        xml.writeAttribute("SanityCheckRight",
                           QString::fromStdString(m_description.sanityCheckRight));
        xml.writeAttribute("SanityCheckAxis", QString::fromStdString(m_description.sanityCheckAxis));
        if (m_description.sanityCheckTolerance != 1e-9)
            xml.writeAttribute("SanityCheckTolerance",
                               QString::fromStdString(num(m_description.sanityCheckTolerance)));
    }
    if (!m_description.ignoredWarnings.empty()) {
        std::string names;
        for (const auto &n : m_description.ignoredWarnings)
            names += (names.empty() ? "" : " ") + n;
        xml.writeAttribute("IgnoreWarnings", QString::fromStdString(names));
    }
    xml.writeEndElement();

    // Munged form: positions relative to the reference body's horizontal position, optionally
    // rotated about the vertical so that the reference body's heading is +X.
    Eigen::Vector3d mungeOffset = Eigen::Vector3d::Zero();
    Eigen::Quaterniond mungeTurn = Eigen::Quaterniond::Identity();
    if (form == ModelStateForm::Munged && m_fitnessBody) {
        const Eigen::Vector3d p = m_fitnessBody->position();
        const int up = m_global.yUp ? 1 : 2;
        const int side = m_global.yUp ? 2 : 1;
        mungeOffset = p;
        mungeOffset[up] = 0;
        if (mungeRotation) {
            const Eigen::Vector3d heading =
                m_fitnessBody->orientation() * Eigen::Vector3d::UnitX();
            const double angle = std::atan2(heading[side], heading[0]);
            Eigen::Vector3d axis = Eigen::Vector3d::Zero();
            axis[up] = m_global.yUp ? -1 : 1;
            mungeTurn = Eigen::AngleAxisd(-angle, axis);
        }
    }

    std::set<std::string> written;
    std::map<std::string, const Joint *> firstJointAsBody2;
    for (const auto &j : m_joints) // alphabetical
        if (j->body2() && !firstJointAsBody2.count(j->body2()->id()))
            firstJointAsBody2[j->body2()->id()] = j.get();

    auto jointById = [this](const std::string &id) -> const Joint * {
        for (const auto &j : m_joints)
            if (j->id() == id)
                return j.get();
        return nullptr;
    };

    for (const XmlElement &e : m_description.document.elements) {
        if (e.name == "IOCONTROL" || e.name == "STATE" || e.name == "WAREHOUSE")
            continue;
        static const std::set<std::string> known = {
            "GLOBAL", "ENVIRONMENT", "INTERFACE", "BODY",       "JOINT",   "GEOM",
            "MUSCLE", "DRIVER",      "DATATARGET", "REPORTER", "MARKER", "CONTROLLER"};
        if (!known.count(e.name))
            continue;
        AttributeList attributes;
        std::string id;
        for (const auto &a : e.attributes) {
            attributes.emplace_back(a.name, a.value);
            if (iequals(a.name, "ID"))
                id = trim(a.value);
        }

        if (e.name == "GLOBAL") {
            removeAttribute(attributes, "OutputModelStateAtTime");
            removeAttribute(attributes, "OutputModelStateAtCycle");
            removeAttribute(attributes, "AbortAfterModelStateOutput");
            // The corrections in force by name, so that a --corrections override survives a
            // reload and a correction added later does not change the saved model.
            setAttribute(attributes, "Corrections", m_description.corrections.text());
        } else if (e.name == "BODY") {
            if (const Body *b = findBody(id)) {
                // Explicit mass properties (and, when they came from a mesh, its offset).
                for (const auto &[name, value] : explicitMassAttributes(b->description(), num))
                    setAttribute(attributes, name, value);
                const Eigen::Vector3d p = b->position(), v = b->linearVelocity(),
                                      w = b->angularVelocity();
                const Eigen::Quaterniond q = b->orientation().normalized();
                const Joint *link = nullptr;
                const Body *parent = nullptr;
                if (auto it = firstJointAsBody2.find(id);
                    form == ModelStateForm::Relative && it != firstJointAsBody2.end()) {
                    link = it->second;
                    parent = link->body1();
                    if (parent && !written.count(parent->id())) {
                        parent = nullptr;
                        link = nullptr;
                    }
                }
                if (form == ModelStateForm::Relative && parent) {
                    const Eigen::Quaterniond qp = parent->orientation().normalized();
                    std::string position;
                    const JointType t = link->type();
                    if (t == JointType::Hinge || t == JointType::Ball ||
                        t == JointType::Universal) {
                        Eigen::Vector3d a1, a2;
                        if (t == JointType::Hinge) {
                            auto *h = static_cast<const HingeJoint *>(link);
                            a1 = h->anchor();
                            a2 = h->anchor2();
                        } else if (t == JointType::Ball) {
                            auto *bj = static_cast<const BallJoint *>(link);
                            a1 = bj->anchor();
                            a2 = bj->anchor2();
                        } else {
                            auto *u = static_cast<const UniversalJoint *>(link);
                            a1 = u->anchor();
                            a2 = u->anchor2();
                        }
                        position = parent->id() + " " + vec(parent->pointToLocal(a1)) + " " +
                                   vec(b->pointToLocal(a2));
                    } else {
                        position = pointIn(parent, p);
                    }
                    setAttribute(attributes, "Position", position);
                    setAttribute(attributes, "Quaternion",
                                 parent->id() + " " + angleAxisDegrees(qp.conjugate() * q));
                    setAttribute(attributes, "LinearVelocity",
                                 parent->id() + " " +
                                     vec(qp.conjugate() * (v - parent->linearVelocity())));
                    setAttribute(attributes, "AngularVelocity",
                                 parent->id() + " " +
                                     vec(qp.conjugate() * (w - parent->angularVelocity())));
                } else {
                    const Eigen::Vector3d pw = mungeTurn * (p - mungeOffset);
                    setAttribute(attributes, "Position", worldPositionText(pw, num));
                    setAttribute(attributes, "Quaternion", worldQuaternionText(mungeTurn * q, num));
                    setAttribute(attributes, "LinearVelocity", vec(mungeTurn * v));
                    setAttribute(attributes, "AngularVelocity", vec(mungeTurn * w));
                }
                written.insert(id);
            }
        } else if (e.name == "JOINT") {
            if (const Joint *j = jointById(id)) {
                const Body *b1 = j->body1();
                const Body *b2 = j->body2();
                switch (j->type()) {
                case JointType::Hinge: {
                    auto *h = static_cast<const HingeJoint *>(j);
                    setAttribute(attributes, "HingeAnchor", pointIn(b1, h->anchor()));
                    setAttribute(attributes, "HingeAxis", directionIn(b1, h->axis()));
                    setAttribute(attributes, "Body2HingeAnchor", pointIn(b2, h->anchor2()));
                    setAttribute(attributes, "Body2HingeAxis", directionIn(b2, h->axis()));
                    setAttribute(attributes, "StartAngleReference", num(h->angle()));
                    break;
                }
                case JointType::Ball: {
                    auto *bj = static_cast<const BallJoint *>(j);
                    setAttribute(attributes, "BallAnchor", pointIn(b1, bj->anchor()));
                    setAttribute(attributes, "Body2BallAnchor", pointIn(b2, bj->anchor2()));
                    break;
                }
                case JointType::Universal: {
                    auto *u = static_cast<const UniversalJoint *>(j);
                    setAttribute(attributes, "UniversalAnchor", pointIn(b1, u->anchor()));
                    setAttribute(attributes, "UniversalAxis1", directionIn(b1, u->axis1()));
                    setAttribute(attributes, "UniversalAxis2", directionIn(b1, u->axis2()));
                    break;
                }
                case JointType::Slider: {
                    auto *s = static_cast<const SliderJoint *>(j);
                    setAttribute(attributes, "SliderAxis", directionIn(b1, s->axis()));
                    setAttribute(attributes, "StartDistanceReference", num(s->distance()));
                    break;
                }
                case JointType::FloatingHinge: {
                    auto *f = static_cast<const FloatingHingeJoint *>(j);
                    setAttribute(attributes, "FloatingHingeAxis", directionIn(b1, f->axis()));
                    setAttribute(attributes, "StartAngleReference", num(f->angle()));
                    break;
                }
                case JointType::AMotor: {
                    auto *m = static_cast<const AMotorJoint *>(j);
                    setAttribute(attributes, "Axis", directionIn(b1, m->axis()));
                    break;
                }
                case JointType::Fixed:
                    break;
                }
            }
        } else if (e.name == "GEOM") {
            for (const auto &g : m_geoms)
                if (g->id() == id) {
                    const auto &d = g->description();
                    setAttribute(attributes, "Position", g->body()->id() + " " + vec(d.offset));
                    setAttribute(attributes, "Quaternion",
                                 g->body()->id() + " " + quat(d.offsetOrientation));
                }
        } else if (e.name == "MUSCLE") {
            if (const Muscle *m = findMuscle(id)) {
                // Attachments in their bodies' frames, which do not change as the bodies move.
                const StrapDescription &s = m->description().strap;
                auto local = [](const AttachmentDescription &a) {
                    return (a.bodyID.empty() ? std::string("World") : a.bodyID) + " " +
                           vec(a.bodyID.empty() ? a.world : a.local);
                };
                setAttribute(attributes, "Origin", local(s.origin));
                setAttribute(attributes, "Insertion", local(s.insertion));
                if (s.type == StrapType::ThreePoint)
                    setAttribute(attributes, "MidPoint", local(s.viaPoints[0]));
                if (s.type == StrapType::NPoint)
                    for (size_t i = 0; i < s.viaPoints.size(); ++i)
                        setAttribute(attributes, "ViaPoint" + std::to_string(i),
                                     local(s.viaPoints[i]));
                const std::string cylinderBody =
                    s.cylinderBodyID.empty() ? std::string("World") : s.cylinderBodyID;
                if (s.type == StrapType::CylinderWrap) {
                    setAttribute(attributes, "CylinderPosition",
                                 cylinderBody + " " + vec(s.cylinderPosition));
                    setAttribute(attributes, "CylinderRadius", num(s.cylinderRadius));
                }
                if (s.type == StrapType::TwoCylinderWrap) {
                    setAttribute(attributes, "Cylinder1Position",
                                 cylinderBody + " " + vec(s.cylinderPosition));
                    setAttribute(attributes, "Cylinder1Radius", num(s.cylinderRadius));
                    setAttribute(attributes, "Cylinder2Position",
                                 cylinderBody + " " + vec(s.cylinder2Position));
                    setAttribute(attributes, "Cylinder2Radius", num(s.cylinder2Radius));
                }
                if (s.type == StrapType::CylinderWrap || s.type == StrapType::TwoCylinderWrap) {
                    removeAttribute(attributes, "CylinderAxis");
                    setAttribute(attributes, "CylinderQuaternion",
                                 cylinderBody + " " + quat(s.cylinderOrientation));
                }
                // Our additions: the strap's state, and the muscle type's own state.
                setAttribute(attributes, "StrapLength", num(m->strap().length()));
                setAttribute(attributes, "StrapVelocity", num(m->strap().velocity()));
                for (const auto &[name, value] : m->stateAttributes())
                    setAttribute(attributes, name, value);
            }
        } else if (e.name == "CONTROLLER") {
            for (const auto &c : m_controllers)
                if (c->id() == id && c->started()) {
                    setAttribute(attributes, "Setpoint", num(c->setpoint()));
                    setAttribute(attributes, "Integral", num(c->integral()));
                    setAttribute(attributes, "PreviousError", num(c->previousError()));
                    setAttribute(attributes, "Activation", num(c->activation()));
                }
        } else if (e.name == "REPORTER") {
            for (const auto &r : m_reporters)
                if (r->id() == id) {
                    const auto &d = r->description();
                    if (d.type == ReporterType::Torque) {
                        setAttribute(attributes, "PivotPoint", r->body()->id() + " " + vec(d.offset));
                        setAttribute(attributes, "Axis", r->body()->id() + " " + vec(d.axis));
                        continue;
                    }
                    setAttribute(attributes, "Position", r->body()->id() + " " + vec(d.offset));
                    setAttribute(attributes, "Quaternion",
                                 r->body()->id() + " " + quat(d.offsetOrientation));
                }
        }

        xml.writeStartElement(QString::fromStdString(e.name));
        for (const auto &[n, v] : attributes)
            xml.writeAttribute(QString::fromStdString(n), QString::fromStdString(v));
        xml.writeEndElement();
    }
    xml.writeEndElement();
    xml.writeEndDocument();

    QSaveFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
        message = "cannot write the model state file " + path + ": " +
                  file.errorString().toStdString();
        return false;
    }
    return true;
}

} // namespace gaitsym
