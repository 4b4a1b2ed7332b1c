// SPDX-License-Identifier: GPL-3.0-or-later
// ModelReferences: the references between elements of a model text as the parser reads them,
// what goes with a deleted element, renames, fresh IDs and where new elements go.
#include "TestModels.h"
#include "TestRegistry.h"

#include "config/ModelReferences.h"
#include "config/XmlReader.h"

#include <QString>

#include <algorithm>

using namespace gaitsym;
using namespace gaitsym::test;

namespace {

const std::string kGlobal =
    R"xml(<GLOBAL GravityVector="0 0 -9.81" IntegrationStepSize="1e-4" ERP="0.2" CFM="1e-10"
 ContactMaxCorrectingVel="100" ContactSurfaceLayer="0.001" AllowInternalCollisions="false"
 BMR="0" TimeLimit="0" MechanicalEnergyLimit="0" MetabolicEnergyLimit="0"
 FitnessType="DistanceTravelled" DistanceTravelledBodyID=")xml";

// A model around `elements`, with GLOBAL's distance measured on `distanceBody`.
std::string modelText(const std::string &elements, const std::string &distanceBody)
{
    return "<?xml version=\"1.0\"?>\n<GAITSYMODE>\n  <IOCONTROL OldStyleInputs=\"false\"/>\n  " +
           kGlobal + distanceBody + "\"/>\n" + elements + "</GAITSYMODE>\n";
}

std::string body(const std::string &id, const std::string &position,
                 const std::string &quaternion = "1 0 0 0")
{
    return "  <BODY ID=\"" + id + "\" Mass=\"1\" MOI=\"0.1 0.1 0.1 0 0 0\" Position=\"" + position +
           "\" Quaternion=\"" + quaternion +
           "\" LinearVelocity=\"0 0 0\" AngularVelocity=\"0 0 0\"/>\n";
}

// A Minetti-Alexander muscle with the given strap attributes.
std::string muscle(const std::string &id, const std::string &strap)
{
    return "  <MUSCLE ID=\"" + id + "\" Type=\"MinettiAlexander\" " + strap +
           " PCA=\"0.001\" FibreLength=\"0.1\" ForcePerUnitArea=\"300000\" VMaxFactor=\"8.4\" "
           "ActivationK=\"0.17\"/>\n";
}

std::string twoPoint(const std::string &from, const std::string &to)
{
    return "Strap=\"TwoPoint\" OriginBodyID=\"" + from + "\" Origin=\"" + from +
           " 0 0 0\" InsertionBodyID=\"" + to + "\" Insertion=\"" + to + " 0 0 0\"";
}

std::string driver(const std::string &id, const std::string &target)
{
    return "  <DRIVER ID=\"" + id + "\" Type=\"Fixed\" Target=\"" + target + "\" Value=\"0.5\"/>\n";
}

XmlDocument read(const std::string &text)
{
    DiagnosticList diagnostics;
    XmlDocument doc = readXmlText(text, "refs.xml", ParseLimits(), diagnostics);
    if (diagnostics.hasErrors())
        qWarning("%s", diagnostics.formatAll().c_str());
    return doc;
}

// The model must be one the parser accepts, so that every reference tested is a real one.
bool parsesCleanly(const std::string &text)
{
    const ModelDescription d = parse(text, "refs.xml");
    if (d.diagnostics.hasErrors())
        qWarning("%s", d.diagnostics.formatAll().c_str());
    return !d.diagnostics.hasErrors();
}

size_t indexOf(const XmlDocument &doc, const std::string &id)
{
    for (size_t i = 0; i < doc.elements.size(); ++i)
        for (const auto &a : doc.elements[i].attributes)
            if (a.name == "ID" && a.value == id)
                return i;
    qFatal("no element %s", id.c_str());
    return 0;
}

// The IDs (or, for elements without one, the element names) of elements, in order.
std::vector<std::string> names(const XmlDocument &doc, const std::vector<size_t> &elements)
{
    std::vector<std::string> result;
    for (size_t i : elements) {
        std::string name = doc.elements[i].name;
        for (const auto &a : doc.elements[i].attributes)
            if (a.name == "ID")
                name = a.value;
        result.push_back(name);
    }
    return result;
}

QString slice(const std::string &text, const TextRange &range)
{
    return QString::fromStdString(text).mid(qsizetype(range.begin),
                                            qsizetype(range.end - range.begin));
}

std::string applied(const std::string &text, const std::vector<TextReplacement> &edits)
{
    QString t = QString::fromStdString(text);
    for (auto it = edits.rbegin(); it != edits.rend(); ++it)
        t.replace(qsizetype(it->range.begin), qsizetype(it->range.end - it->range.begin),
                  QString::fromStdString(it->text));
    return t.toStdString();
}

std::string replaced(std::string text, const std::string &from, const std::string &to)
{
    for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
    return text;
}

using Names = std::vector<std::string>;

// Elements naming the body Thigh in every way the parser reads a body ID, and some that do not.
std::string thighModel()
{
    const std::string wrap =
        "Strap=\"CylinderWrap\" OriginBodyID=\"Pelvis\" Origin=\"Pelvis 0 0 0\" "
        "InsertionBodyID=\"Shank\" Insertion=\"Shank 0 0 0\" CylinderBodyID=\"Thigh\" "
        "CylinderPosition=\"World 0 0 0.75\" CylinderRadius=\"0.03\" CylinderAxis=\"World 0 1 0\"";
    return modelText(
        "  <INTERFACE TrackBodyID=\"Thigh\"/>\n" + body("Pelvis", "0 0 1") +
            body("Thigh", "Pelvis 0 0 -0.3") + body("Shank", "0 0 0.4") +
            R"xml(  <JOINT ID="Hip" Type="Hinge" Body1ID="Pelvis" Body2ID="Thigh" HingeAnchor="World 0 0 0.85" HingeAxis="World 0 1 0"/>
  <JOINT ID="Knee" Type="Hinge" Body1ID="Pelvis" Body2ID="Shank" HingeAnchor="Thigh 0 0 -0.25" HingeAxis="World 0 1 0"/>
  <JOINT ID="Ankle" Type="Hinge" Body1ID="Shank" Body2ID="World" HingeAnchor="World 0 0 0.2" HingeAxis="World 0 1 0"/>
  <GEOM ID="ThighGeom" Type="Sphere" BodyID="Thigh" Position="Thigh 0 0 0" Quaternion="1 0 0 0" Radius="0.05"/>
  <GEOM ID="ShankGeom" Type="Sphere" BodyID="Shank" Position="World 0 0 0.2" Quaternion="Thigh 1 0 0 0" Radius="0.05"/>
  <MARKER ID="ThighMarker" BodyID="Thigh"/>
)xml" + muscle("OriginMuscle", twoPoint("Thigh", "Shank")) +
            muscle("InsertionMuscle", twoPoint("Pelvis", "Thigh")) +
            muscle("MidMuscle", "Strap=\"ThreePoint\" OriginBodyID=\"Pelvis\" Origin=\"Pelvis 0 "
                                "0 0\" MidPointBodyID=\"Thigh\" MidPoint=\"World 0.05 0 0.7\" "
                                "InsertionBodyID=\"Shank\" Insertion=\"Shank 0 0 0\"") +
            muscle("ViaMuscle", "Strap=\"NPoint\" OriginBodyID=\"Pelvis\" Origin=\"Pelvis 0 0 "
                                "0\" ViaPoint0=\"World 0.05 0 0.8\" ViaPoint0BodyID=\"Pelvis\" "
                                "ViaPoint1=\"World 0.05 0 0.6\" ViaPointBody1=\"Thigh\" "
                                "InsertionBodyID=\"Shank\" Insertion=\"Shank 0 0 0\"") +
            muscle("ViaStringMuscle",
                   "Strap=\"NPoint\" OriginBodyID=\"Pelvis\" Origin=\"Pelvis 0 0 0\" "
                   "ViaPoint0=\"Thigh 0.05 0 0\" ViaPoint0BodyID=\"Pelvis\" "
                   "InsertionBodyID=\"Shank\" Insertion=\"Shank 0 0 0\"") +
            muscle("WrapMuscle", wrap) + muscle("ShankMuscle", twoPoint("Pelvis", "Shank")) +
            R"xml(  <REPORTER ID="ThighReporter" Type="Position" BodyID="Thigh"/>
  <REPORTER ID="PivotReporter" Type="Torque" BodyID="Shank" PivotPoint="Thigh 0 0 -0.25" MuscleID="ShankMuscle"/>
  <DATATARGET ID="ThighTarget" Type="Scalar" DataType="XP" Target="Thigh" TargetTimes="0 1" TargetValues="0 0.1"/>
  <DATATARGET ID="EnergyTarget" Type="Scalar" DataType="MetabolicEnergy" Target="Thigh" TargetTimes="0 1" TargetValues="0 1"/>
)xml" + driver("OriginDriver", "OriginMuscle") +
            driver("ShankDriver", "ShankMuscle"),
        "Thigh");
}

} // namespace

class TestReferences : public QObject {
    Q_OBJECT

private slots:
    void referencesAreListedInTextOrderWithTheirIdTokens()
    {
        const std::string text = thighModel();
        QVERIFY(parsesCleanly(text));
        const XmlDocument doc = read(text);
        const auto refs = findReferences(doc, text);
        // Every range covers its ID, exactly, and they come in text order.
        for (size_t i = 0; i < refs.size(); ++i) {
            QCOMPARE(slice(text, refs[i].range), QString::fromStdString(refs[i].id));
            QVERIFY(refs[i].exact);
            if (i)
                QVERIFY(refs[i].range.begin > refs[i - 1].range.begin);
        }
        // World is no element; numbers are not IDs.
        for (const auto &r : refs)
            QVERIFY(r.id == "Pelvis" || r.id == "Thigh" || r.id == "Shank" ||
                    r.id == "OriginMuscle" || r.id == "ShankMuscle");
        // The references of the Knee joint: its two bodies and the body of its anchor string.
        std::vector<std::string> knee;
        const size_t kneeIndex = indexOf(doc, "Knee");
        for (const auto &r : refs)
            if (r.element == kneeIndex)
                knee.push_back(doc.elements[r.element].attributes[r.attribute].name + "=" + r.id);
        QCOMPARE(knee, Names({"Body1ID=Pelvis", "Body2ID=Shank", "HingeAnchor=Thigh"}));
        QCOMPARE(refs.size(), size_t(56));
        // The one reference the parser does not read: an energy data target has no target.
        const auto unread =
            std::count_if(refs.begin(), refs.end(), [](auto &r) { return !r.read; });
        QCOMPARE(unread, 1);
        QCOMPARE(
            names(
                doc,
                {std::find_if(refs.begin(), refs.end(), [](auto &r) { return !r.read; })->element}),
            Names({"EnergyTarget"}));
    }

    void deletingABodyTakesEverythingThatNamesIt()
    {
        const std::string text = thighModel();
        const XmlDocument doc = read(text);
        const Dependents d = dependentsOf(doc, text, indexOf(doc, "Thigh"));
        // Body1ID/Body2ID, an anchor string, GEOM BodyID and a Quaternion string, MARKER
        // BodyID, each body attribute of a muscle and a via point string, REPORTER BodyID and a
        // PivotPoint string, DATATARGET Target, and the driver of a muscle that goes.
        QCOMPARE(
            names(doc, d.elements),
            Names({"Hip", "Knee", "ThighGeom", "ShankGeom", "ThighMarker", "OriginMuscle",
                   "InsertionMuscle", "MidMuscle", "ViaMuscle", "ViaStringMuscle", "WrapMuscle",
                   "ThighReporter", "PivotReporter", "ThighTarget", "OriginDriver"}));
        // The settings stay and need another body.
        QCOMPARE(d.settings.size(), size_t(2));
        QCOMPARE(doc.elements[d.settings[0].element].name, std::string("GLOBAL"));
        QCOMPARE(doc.elements[d.settings[0].element].attributes[d.settings[0].attribute].name,
                 std::string("DistanceTravelledBodyID"));
        QCOMPARE(slice(text, d.settings[0].range), QString("Thigh"));
        QCOMPARE(doc.elements[d.settings[1].element].name, std::string("INTERFACE"));
        QCOMPARE(doc.elements[d.settings[1].element].attributes[d.settings[1].attribute].name,
                 std::string("TrackBodyID"));
        // A body nothing names takes nothing with it but its own.
        const Dependents pelvis = dependentsOf(doc, text, indexOf(doc, "ShankMuscle"));
        QCOMPARE(names(doc, pelvis.elements), Names({"PivotReporter", "ShankDriver"}));
        QVERIFY(pelvis.settings.empty());
    }

    void deletingAMarkerTakesTheBodiesPlacedOnItAndTheirs()
    {
        const std::string text = modelText(
            body("Pelvis", "0 0 1") +
                "  <MARKER ID=\"HipMarker\" BodyID=\"Pelvis\" Position=\"Pelvis 0 0 -0.1\"/>\n"
                "  <MARKER ID=\"KneeMarker\" BodyID=\"World\" Position=\"0 0 0.5\"/>\n" +
                body("Thigh", "HipMarker") + body("Shank", "KneeMarker HipMarker") +
                body("Foot", "0 0 0.1", "HipMarker") + body("Free", "0 0 2") +
                R"xml(  <JOINT ID="Knee" Type="Hinge" Body1ID="Thigh" Body2ID="Free" HingeAnchor="World 0 0 0.5" HingeAxis="World 0 1 0"/>
  <JOINT ID="Ankle" Type="Hinge" Body1ID="Shank" Body2ID="Foot" HingeAnchor="World 0 0 0.1" HingeAxis="World 0 1 0"/>
  <GEOM ID="Sole" Type="Sphere" BodyID="Foot" Position="Foot 0 0 0" Quaternion="1 0 0 0" Radius="0.05"/>
)xml",
            "Pelvis");
        QVERIFY(parsesCleanly(text));
        const XmlDocument doc = read(text);
        // A one-marker Position, both markers of a two-marker Position, a one-marker
        // Quaternion; then the joints and geoms of those bodies.
        QCOMPARE(names(doc, dependentsOf(doc, text, indexOf(doc, "HipMarker")).elements),
                 Names({"Thigh", "Shank", "Foot", "Knee", "Ankle", "Sole"}));
        QCOMPARE(names(doc, dependentsOf(doc, text, indexOf(doc, "KneeMarker")).elements),
                 Names({"Shank", "Ankle"}));
        const Dependents pelvis = dependentsOf(doc, text, indexOf(doc, "Pelvis"));
        QCOMPARE(names(doc, pelvis.elements),
                 Names({"HipMarker", "Thigh", "Shank", "Foot", "Knee", "Ankle", "Sole"}));
        QCOMPARE(pelvis.settings.size(), size_t(1));
        // The two markers of "KneeMarker HipMarker" are two references, each its own token.
        std::vector<QString> shank;
        for (const auto &r : findReferences(doc, text))
            if (r.element == indexOf(doc, "Shank"))
                shank.push_back(slice(text, r.range) + QString::number(r.token));
        QCOMPARE(shank, std::vector<QString>({"KneeMarker0", "HipMarker1"}));
    }

    void deletingAMuscleOrADataTargetTakesItsDriversAndControllers()
    {
        const std::string text = modelText(
            body("Thigh", "0 0 1") + body("Shank", "0 0 0.5") +
                muscle("Vastus", twoPoint("Thigh", "Shank")) +
                muscle("Other", twoPoint("Thigh", "World")) + driver("VastusDriver", "Vastus") +
                R"xml(  <CONTROLLER ID="VastusLength" Type="PIDMuscleLength" MuscleID="Vastus" NominalLength="0.5" Kp="1" Ki="0" Kd="0"/>
)xml" + driver("LengthDriver", "VastusLength") +
                R"xml(  <REPORTER ID="VastusTorque" Type="Torque" BodyID="Shank" PivotPoint="World 0 0 0.5" MuscleID="Vastus"/>
  <DATATARGET ID="ShankTarget" Type="Vector" Target="Shank" TargetTimes="0 1" TargetValues="0 0 0.5 0 0 0.5"/>
  <CONTROLLER ID="Matcher" Type="PIDTargetMatch" MuscleID="Other" DataTargetID="ShankTarget" Kp="1" Ki="0" Kd="0"/>
)xml" + driver("MatcherDriver", "Matcher") +
                driver("OtherDriver", "Other"),
            "Thigh");
        QVERIFY(parsesCleanly(text));
        const XmlDocument doc = read(text);
        // A driver of the muscle, a controller of it and that controller's driver, a torque
        // reporter measuring it.
        QCOMPARE(names(doc, dependentsOf(doc, text, indexOf(doc, "Vastus")).elements),
                 Names({"VastusDriver", "VastusLength", "LengthDriver", "VastusTorque"}));
        // A controller matching a data target, and its driver.
        QCOMPARE(names(doc, dependentsOf(doc, text, indexOf(doc, "ShankTarget")).elements),
                 Names({"Matcher", "MatcherDriver"}));
        QCOMPARE(names(doc, dependentsOf(doc, text, indexOf(doc, "VastusLength")).elements),
                 Names({"LengthDriver"}));
        // A body takes everything above it in the chain.
        QCOMPARE(names(doc, dependentsOf(doc, text, indexOf(doc, "Shank")).elements),
                 Names({"Vastus", "VastusDriver", "VastusLength", "LengthDriver", "VastusTorque",
                        "ShankTarget", "Matcher", "MatcherDriver"}));
        QCOMPARE(names(doc, dependentsOf(doc, text, indexOf(doc, "Thigh")).elements),
                 Names({"Vastus", "Other", "VastusDriver", "VastusLength", "LengthDriver",
                        "VastusTorque", "Matcher", "MatcherDriver", "OtherDriver"}));
        QVERIFY(dependentsOf(doc, text, indexOf(doc, "MatcherDriver")).elements.empty());
    }

    void deletingAJointGeomOrReporterTakesTheDataTargetsOnIt()
    {
        const std::string text = modelText(
            body("Thigh", "0 0 1") +
                R"xml(  <JOINT ID="Hip" Type="Hinge" Body1ID="Thigh" Body2ID="World" HingeAnchor="World 0 0 1" HingeAxis="World 0 1 0"/>
  <GEOM ID="Foot" Type="Sphere" BodyID="Thigh" Position="Thigh 0 0 -0.5" Quaternion="1 0 0 0" Radius="0.05"/>
  <REPORTER ID="Toe" Type="Position" BodyID="Thigh" Position="Thigh 0 0 -0.5"/>
  <DATATARGET ID="HipAngle" Type="Scalar" DataType="Angle" Target="Hip" TargetTimes="0" TargetValues="0"/>
  <DATATARGET ID="FootHeight" Type="Scalar" DataType="ZP" TargetID="Foot" TargetTimes="0" TargetValues="0"/>
  <DATATARGET ID="ToePath" Type="Vector" Target="Toe" TargetTimes="0" TargetValues="0 0 0.5"/>
)xml",
            "Thigh");
        QVERIFY(parsesCleanly(text));
        const XmlDocument doc = read(text);
        QCOMPARE(names(doc, dependentsOf(doc, text, indexOf(doc, "Hip")).elements),
                 Names({"HipAngle"}));
        QCOMPARE(names(doc, dependentsOf(doc, text, indexOf(doc, "Foot")).elements),
                 Names({"FootHeight"}));
        QCOMPARE(names(doc, dependentsOf(doc, text, indexOf(doc, "Toe")).elements),
                 Names({"ToePath"}));
        QCOMPARE(names(doc, dependentsOf(doc, text, indexOf(doc, "Thigh")).elements),
                 Names({"Hip", "Foot", "Toe", "HipAngle", "FootHeight", "ToePath"}));
    }

    void renameChangesTheIdInEveryStringAndNothingElse()
    {
        // {B} is the body renamed; every other byte must stay as it is.
        const std::string tmpl =
            "<?xml version=\"1.0\"?>\n<!-- Pelvis stays Pelvis in comments -->\n<GAITSYMODE>\n"
            "  <IOCONTROL OldStyleInputs=\"false\"/>\n  " +
            kGlobal + "{B}\"/>\n  <INTERFACE TrackBodyID=\"{B}\"/>\n" +
            "  <BODY ID=\" {B} \" Mass=\"1\" MOI=\"0.1 0.1 0.1 0 0 0\" Position=\"0.1 0 0\"\n"
            "   Quaternion=\"1 0 0 0\" LinearVelocity=\"0 0 0\" AngularVelocity=\"0 0 0\"/>\n" +
            body("PelvisTwin", "{B} 0.1 0 0", "{B}   90d 0 0 1") +
            body("Pelvis2", "{B} 0 0 0.5 0 0 -0.5") +
            "  <BODY ID=\"Moving\" Mass=\"1\" MOI=\"0.1 0.1 0.1 0 0 0\" Position=\"0 0 2\" "
            "Quaternion=\"1 0 0 0\" LinearVelocity=\"{B} 1 0 0\" AngularVelocity=\"{B}\t0 0 "
            "1\"/>\n"
            "  <MARKER ID=\"M\" BodyID=\"{B}\" Position=\"{B} 0 0 0\" Quaternion=\"{B} 1 0 0 "
            "0\"/>\n"
            "  <JOINT ID=\"J\" Type=\"Hinge\" Body1ID=\"{B}\" Body2ID=\"PelvisTwin\" "
            "HingeAnchor=\"{B} 0 0 0\" HingeAxis=\"{B} 0 1 0\" Body2HingeAxis=\"PelvisTwin 0 1 "
            "0\"/>\n" +
            muscle("PelvisMuscle",
                   "Strap=\"NPoint\" OriginBodyID=\"{B}\" Origin=\"{B} 0.1 0 0\" ViaPoint0=\"{B} "
                   "0.2 0 0\" ViaPoint0BodyID=\"{B}\" InsertionBodyID=\"Pelvis2\" "
                   "Insertion=\"Pelvis2 0 0 0\"") +
            "  <DATATARGET ID=\"T\" Type=\"Vector\" Target=\"{B}\" TargetTimes=\"0\" "
            "TargetValues=\"0 0 1\"/>\n</GAITSYMODE>\n";
        const std::string text = replaced(tmpl, "{B}", "Pelvis");
        QVERIFY(parsesCleanly(text));
        const XmlDocument doc = read(text);
        const auto edits = renameEdits(doc, text, indexOf(doc, " Pelvis "), "Hips");
        QCOMPARE(edits.size(), size_t(19));
        for (size_t i = 1; i < edits.size(); ++i)
            QVERIFY(edits[i].range.begin >= edits[i - 1].range.end);
        QCOMPARE(applied(text, edits), replaced(tmpl, "{B}", "Hips"));
        // The renamed text reads as the same model.
        QVERIFY(parsesCleanly(applied(text, edits)));
    }

    void renameLeavesASameNamedElementOfAnotherKindAlone()
    {
        const std::string text = modelText(
            body("Knee", "0 0 1") + body("Shank", "0 0 0.5") +
                R"xml(  <JOINT ID="Knee" Type="Hinge" Body1ID="Knee" Body2ID="Shank" HingeAnchor="Knee 0 0 0" HingeAxis="World 0 1 0"/>
  <DATATARGET ID="KneeTarget" Type="Scalar" DataType="XP" Target="Knee" TargetTimes="0" TargetValues="0"/>
)xml" + muscle("Vastus", twoPoint("Knee", "Shank")) +
                R"xml(  <CONTROLLER ID="Vastus" Type="PIDMuscleLength" MuscleID="Vastus" NominalLength="0.5" Kp="1" Ki="0" Kd="0"/>
)xml" + driver("VastusDriver", "Vastus"),
            "Shank");
        QVERIFY(parsesCleanly(text)); // with warnings about the shared IDs
        const XmlDocument doc = read(text);
        const size_t kneeBody = 2, joint = 4, vastus = 6, controller = 7;
        QCOMPARE(doc.elements[joint].name, std::string("JOINT"));
        QCOMPARE(doc.elements[controller].name, std::string("CONTROLLER"));
        // A data target's Target looks for a BODY before a JOINT: the joint's ID is its only
        // place.
        const auto jointEdits = renameEdits(doc, text, joint, "KneeJoint");
        QCOMPARE(jointEdits.size(), size_t(1));
        QCOMPARE(jointEdits[0].range.begin, doc.elements[joint].attributes[0].valueRange.begin);
        QCOMPARE(renameEdits(doc, text, kneeBody, "Thigh").size(), size_t(6));
        const std::string renamed = applied(text, renameEdits(doc, text, kneeBody, "Thigh"));
        QVERIFY(
            renamed.find("<JOINT ID=\"Knee\" Type=\"Hinge\" Body1ID=\"Thigh\" Body2ID=\"Shank\" "
                         "HingeAnchor=\"Thigh 0 0 0\"") != std::string::npos);
        QVERIFY(renamed.find("Target=\"Thigh\"") != std::string::npos);
        // A driver's Target looks for a MUSCLE before a CONTROLLER.
        QCOMPARE(renameEdits(doc, text, controller, "VastusPID").size(), size_t(1));
        const auto muscleEdits = renameEdits(doc, text, vastus, "Vasti");
        QCOMPARE(muscleEdits.size(), size_t(3)); // the ID, CONTROLLER MuscleID, DRIVER Target
        QCOMPARE(referencedElement(doc, findReferences(doc, text).back()), std::optional(vastus));
    }

    void onlyEarlierElementsAreNamed()
    {
        // A forward reference is an error in the parser; renaming the later body leaves it.
        const std::string text =
            modelText("  <MARKER ID=\"Early\" BodyID=\"Late\"/>\n" + body("Late", "0 0 1"), "Late");
        const XmlDocument doc = read(text);
        const auto refs = findReferences(doc, text);
        QCOMPARE(refs.size(), size_t(2));
        QCOMPARE(referencedElement(doc, refs[0]), std::optional<size_t>(3)); // GLOBAL: any body
        QVERIFY(!referencedElement(doc, refs[1]));
        QCOMPARE(renameEdits(doc, text, 3, "Later").size(), size_t(2));
        QVERIFY(dependentsOf(doc, text, 3).elements.empty());
    }

    void numbersAndWorldAreNotReferences()
    {
        // Bodies whose IDs look like numbers: position strings read "Infinity" as a number, but
        // "E1" (no digits before the exponent) as an ID; a Reference attribute reads either.
        const std::string text = modelText(
            body("Infinity", "1e-3 0 1", "90d 0 0 1") + body("E1", "-0.5 +2 .5", "-90d 1 0 0") +
                R"xml(  <JOINT ID="A" Type="Hinge" Body1ID="Infinity" Body2ID="World" HingeAnchor="Infinity 0 0" HingeAxis="E1 0 1 0"/>
  <GEOM ID="G" Type="Sphere" BodyID="E1" Position="0 0 0" Quaternion="1 0 0 0" Radius="0.1" Mu="infinity"/>
)xml" + driver("D", "A B"),
            "World");
        const XmlDocument doc = read(text);
        std::vector<std::string> found;
        for (const auto &r : findReferences(doc, text))
            found.push_back(doc.elements[r.element].attributes[r.attribute].name + "=" + r.id);
        QCOMPARE(found, Names({"Body1ID=Infinity", "HingeAxis=E1", "BodyID=E1"}));
    }

    void entitiesAndWideCharactersAreRenamedWhole()
    {
        // R&D written three ways, with a line break inside a value and a character outside
        // the Basic Multilingual Plane before it (two UTF-16 units).
        const std::string text =
            modelText(body("R&amp;D", "0 0 1") + "  <!-- \xF0\x9D\x94\x85 -->\n" +
                          body("Lab", "&#82;&amp;D\n 0 0 0.5") +
                          "  <MARKER ID=\"M\" BodyID=\"R&#x26;D\" Position=\"0 0 0\"/>\n",
                      "R&amp;D");
        QVERIFY(parsesCleanly(text));
        const XmlDocument doc = read(text);
        const auto refs = findReferences(doc, text);
        QCOMPARE(refs.size(), size_t(3));
        QCOMPARE(slice(text, refs[1].range), QString("&#82;&amp;D"));
        QCOMPARE(refs[1].id, std::string("R&D"));
        const auto edits = renameEdits(doc, text, indexOf(doc, "R&D"), "Lab<2>");
        QCOMPARE(edits.size(), size_t(4));
        const std::string expected =
            modelText(body("Lab&lt;2&gt;", "0 0 1") + "  <!-- \xF0\x9D\x94\x85 -->\n" +
                          body("Lab", "Lab&lt;2&gt;\n 0 0 0.5") +
                          "  <MARKER ID=\"M\" BodyID=\"Lab&lt;2&gt;\" Position=\"0 0 0\"/>\n",
                      "Lab&lt;2&gt;");
        QCOMPARE(applied(text, edits), expected);
    }

    void aValueWithAnEntityOfTheDtdIsRewrittenWhole()
    {
        const std::string text =
            "<?xml version=\"1.0\"?>\n<!DOCTYPE GAITSYMODE [<!ENTITY up \"0 0 1\">]>\n"
            "<GAITSYMODE>\n" +
            body("Pelvis", "0 0 1") + body("Thigh", "Pelvis  &up;", "Pelvis 1 0 0 0") +
            "</GAITSYMODE>\n";
        const XmlDocument doc = read(text);
        const auto refs = findReferences(doc, text);
        QCOMPARE(refs.size(), size_t(2));
        QVERIFY(!refs[0].exact);
        QCOMPARE(slice(text, refs[0].range), QString("Pelvis  &up;"));
        QVERIFY(refs[1].exact);
        const std::string renamed = applied(text, renameEdits(doc, text, 0, "Hips"));
        QCOMPARE(renamed,
                 replaced(replaced(text, "Pelvis  &up;", "Hips  0 0 1"), "Pelvis", "Hips"));
    }

    void unreadAttributesAreRenamedButNothingDependsOnThem()
    {
        const std::string text = modelText(
            body("A", "0 0 1") + body("B", "0 0 0.5") + body("C", "0 0 0") +
                muscle("M", "Strap=\"NPoint\" OriginBodyID=\"A\" Origin=\"A 0 0 0\" "
                            "ViaPoint0=\"A 0 0 0.1\" ViaPointBody0=\"A\" ViaPoint0BodyID=\"B\" "
                            "ViaPoint2=\"C 0 0 0\" ViaPoint2BodyID=\"C\" InsertionBodyID=\"A\" "
                            "Insertion=\"A 0 0 -0.1\"") +
                "  <DRIVER ID=\"D\" Type=\"Fixed\" Target=\"M\" TargetID=\"M\" Value=\"0\"/>\n" +
                R"xml(  <JOINT ID="J" Type="Hinge" Body1ID="A" Body2ID="World" HingeAnchor="A 0 0 0" HingeAxis="A 0 1 0" Body2HingeAxis="B 0 1 0"/>
)xml",
            "A");
        const XmlDocument doc = read(text);
        std::vector<std::string> unread;
        for (const auto &r : findReferences(doc, text))
            if (!r.read)
                unread.push_back(doc.elements[r.element].attributes[r.attribute].name);
        // The second spelling of via point 0's body, a via point after a gap, TargetID beside
        // Target, and GaitSym 2014's Body2HingeAxis.
        QCOMPARE(unread, Names({"ViaPoint0BodyID", "ViaPoint2", "ViaPoint2BodyID", "TargetID",
                                "Body2HingeAxis"}));
        QVERIFY(dependentsOf(doc, text, indexOf(doc, "B")).elements.empty());
        QVERIFY(dependentsOf(doc, text, indexOf(doc, "C")).elements.empty());
        QCOMPARE(renameEdits(doc, text, indexOf(doc, "B"), "B2").size(), size_t(3));
        QCOMPARE(renameEdits(doc, text, indexOf(doc, "M"), "M2").size(), size_t(3));
    }

    void newIdsAreCheckedInWordsForTheUser()
    {
        const std::string text =
            modelText(body("Knee", "0 0 1") + body("Shank", "0 0 0.5") +
                          "  <MARKER ID=\"Hip\" BodyID=\"Knee\"/>\n"
                          "  <JOINT ID=\"Ankle\" Type=\"Hinge\" Body1ID=\"Knee\" Body2ID=\"Shank\" "
                          "HingeAnchor=\"World 0 0 0\" HingeAxis=\"World 0 1 0\"/>\n" +
                          muscle("Vastus", twoPoint("Knee", "Shank")),
                      "Knee");
        const XmlDocument doc = read(text);
        QCOMPARE(idProblem(doc, "BODY", ""), std::string("the ID is empty: give a name"));
        QCOMPARE(idProblem(doc, "BODY", "Left knee"),
                 std::string("\"Left knee\" contains white space: an ID is a single word"));
        QCOMPARE(idProblem(doc, "BODY", "World"),
                 std::string("\"World\" stands for the world in references, so no element can "
                             "be called that"));
        QCOMPARE(idProblem(doc, "JOINT", "2Knee"),
                 std::string("\"2Knee\" does not start with a letter, so position strings could "
                             "not name it"));
        QCOMPARE(idProblem(doc, "BODY", "inf"),
                 std::string("\"inf\" reads as a number in position strings: choose another name"));
        QCOMPARE(idProblem(doc, "BODY", "Shank"),
                 std::string("another BODY is already called \"Shank\" (line 9)"));
        QCOMPARE(idProblem(doc, "GEOM", "Ankle"),
                 std::string("a JOINT is already called \"Ankle\" (line 11), and a DATATARGET's "
                             "Target could name either"));
        QCOMPARE(idProblem(doc, "CONTROLLER", "Vastus"),
                 std::string("a MUSCLE is already called \"Vastus\" (line 12), and a DRIVER's "
                             "Target could name either"));
        QCOMPARE(idProblem(doc, "BODY", "Hip"),
                 std::string("a MARKER is already called \"Hip\" (line 10), and a BODY's Position "
                             "could name either"));
        QCOMPARE(idProblem(doc, "DRIVER", "Ankle"),
                 std::string("a JOINT is already called \"Ankle\" (line 11): elements of "
                             "different kinds should not share an ID either"));
        QVERIFY(isValidId(doc, "BODY", "Knee", indexOf(doc, "Knee"))); // renamed to itself
        QVERIFY(isValidId(doc, "BODY", "Thigh"));
        QVERIFY(!isValidId(doc, "BODY", std::string(257, 'a')));
    }

    void uniqueIdsCountOnFromTheBase()
    {
        const std::string text = modelText(
            body("Knee", "0 0 1") + body("Knee_2", "0 0 1") + body("Hip_9", "0 0 1"), "Knee");
        const XmlDocument doc = read(text);
        QCOMPARE(uniqueId(doc, "Knee"), std::string("Knee_3"));
        QCOMPARE(uniqueId(doc, "Knee_2"), std::string("Knee_3"));
        QCOMPARE(uniqueId(doc, "Hip_9"), std::string("Hip_10"));
        QCOMPARE(uniqueId(doc, "Foot"), std::string("Foot"));
        QCOMPARE(uniqueId(doc, "_2"), std::string("_2"));
    }

    void newElementsGoAfterTheirKindAndWhatTheyName()
    {
        const std::string elements =
            body("Thigh", "0 0 1") + body("Shank", "0 0 0.5") +
            "  <JOINT ID=\"Knee\" Type=\"Fixed\" Body1ID=\"Thigh\" Body2ID=\"Shank\"/>\n" +
            muscle("A", twoPoint("Thigh", "Shank")) + driver("DA", "A") +
            muscle("B", twoPoint("Thigh", "Shank")) + "\t<INTERFACE TrackBodyID=\"Thigh\"/>\n";
        const std::string text = modelText(elements, "Thigh");
        const XmlDocument doc = read(text);
        auto endOf = [&](const std::string &piece) {
            const size_t at = text.find(piece);
            if (at == std::string::npos)
                qFatal("no %s", piece.c_str());
            return std::int64_t(at + piece.size() - 1); // before the piece's line break
        };
        // After the last of its kind, with its indentation.
        Insertion joint = insertionPoint(doc, text, "JOINT", {"Thigh", "Shank"});
        QCOMPARE(joint.position, endOf("Body2ID=\"Shank\"/>\n"));
        QCOMPARE(joint.indentation, std::string("  "));
        // None of its kind: after the kinds before it (a GEOM follows the joints).
        QCOMPARE(insertionPoint(doc, text, "GEOM", {"Shank"}).position,
                 endOf("Body2ID=\"Shank\"/>\n"));
        QCOMPARE(insertionPoint(doc, text, "MARKER", {"Thigh"}).position,
                 endOf(body("Shank", "0 0 0.5")));
        // After the last driver, or after the muscle it drives when that comes later.
        QCOMPARE(insertionPoint(doc, text, "DRIVER", {"A"}).position, endOf(driver("DA", "A")));
        QCOMPARE(insertionPoint(doc, text, "DRIVER", {"B"}).position,
                 endOf(muscle("B", twoPoint("Thigh", "Shank"))));
        const Insertion interface = insertionPoint(doc, text, "INTERFACE", {});
        QCOMPARE(interface.position, endOf("<INTERFACE TrackBodyID=\"Thigh\"/>\n"));
        QCOMPARE(interface.indentation, std::string("\t"));
        // An empty model: after the root's start tag.
        const std::string empty = "<?xml version=\"1.0\"?>\n<GAITSYMODE a=\">\">\n</GAITSYMODE>\n";
        const Insertion first = insertionPoint(read(empty), empty, "GLOBAL", {});
        QCOMPARE(first.position, std::int64_t(empty.find("\n</GAITSYMODE>")));
        QCOMPARE(first.indentation, std::string());
    }

    void referableIdsAreTheEarlierElementsOfTheKinds()
    {
        const std::string text = thighModel();
        const XmlDocument doc = read(text);
        const size_t hip = indexOf(doc, "Hip");
        QCOMPARE(referableIds(doc, hip, "Body1ID"), Names({"World", "Pelvis", "Thigh", "Shank"}));
        QCOMPARE(referableIds(doc, hip, "HingeAnchor"),
                 Names({"World", "Pelvis", "Thigh", "Shank"}));
        QCOMPARE(referableIds(doc, indexOf(doc, "ThighTarget"), "Target"),
                 Names({"Pelvis", "Thigh", "Shank", "Hip", "Knee", "Ankle", "ThighGeom",
                        "ShankGeom", "ThighReporter", "PivotReporter"}));
        QCOMPARE(referableIds(doc, indexOf(doc, "Thigh"), "Position"), Names({"World", "Pelvis"}));
        QCOMPARE(referableIds(doc, 1, "DistanceTravelledBodyID"),
                 Names({"Pelvis", "Thigh", "Shank"}));
        QCOMPARE(referableIds(doc, indexOf(doc, "OriginDriver"), "Target").size(), size_t(7));
        QVERIFY(referableIds(doc, hip, "HingeAxisTypo").empty());
    }
};

GAITSYM_REGISTER_TEST(TestReferences)

#include "tst_references.moc"
