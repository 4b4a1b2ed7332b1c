// SPDX-License-Identifier: GPL-3.0-or-later
// AttributeSchema against the parser: for every element type (and muscle type with strap type)
// a model is written from the schema's own examples and parsed with an attribute observer;
// every attribute the parser asks for must be described, and every described one asked for.
#include "SchemaExamples.h"
#include "TestRegistry.h"

#include "config/AttributeSchema.h"
#include "config/ElementReader.h"
#include "config/ModelDescription.h"
#include "config/StringGrammar.h"

#include <algorithm>
#include <set>

using namespace gaitsym;

namespace {


// One element type to test: an element with one Type and one Strap value (or none).
struct Case {
    const ElementDescription *element;
    std::string type, strap;

    std::string name() const
    {
        std::string n = element->name;
        if (!type.empty())
            n += " Type=\"" + type + "\"";
        if (!strap.empty())
            n += " Strap=\"" + strap + "\"";
        return n;
    }
    std::string id() const
    {
        const AttributeDescription *a = findAttribute(*element, type, strap, "ID");
        return a ? a->example : "";
    }
};

std::vector<Case> casesOf(const ElementDescription &e)
{
    std::vector<Case> cases;
    const std::vector<std::string> none = {""};
    for (const auto &type : e.types.empty() ? none : e.types)
        for (const auto &strap : e.straps.empty() ? none : e.straps)
            cases.push_back({&e, type, strap});
    return cases;
}

// Which alternative of each group the element is written with.
using Choice = std::vector<size_t>;

// The case's element with every attribute (all = true) or with those a dialog always writes,
// each with its example value, and the chosen alternative of each group; `leaveOut` is left
// out whatever the rest says.
std::string writeElement(const Case &c, const Choice &choice, bool all,
                         const std::set<std::string> &leaveOut = {})
{
    const auto groups = groupsFor(*c.element, c.type, c.strap);
    std::set<std::string> chosen, others;
    for (size_t g = 0; g < groups.size(); ++g)
        for (size_t k = 0; k < groups[g]->alternatives.size(); ++k)
            for (const auto &name : groups[g]->alternatives[k])
                (k == choice[g] ? chosen : others).insert(name);
    std::string text = "<" + c.element->name;
    for (const AttributeDescription *a : attributesFor(*c.element, c.type, c.strap)) {
        if (leaveOut.count(a->name))
            continue;
        std::string value = a->example;
        if (a->name == "Type") {
            if (!all && !isAlwaysWritten(*a) && c.type == c.element->defaultType)
                continue;
            value = c.type;
        } else if (a->name == "Strap") {
            value = c.strap;
        } else if (chosen.count(a->name)) {
            // Written: part of the chosen alternative.
        } else if (others.count(a->name) || (!all && !isAlwaysWritten(*a))) {
            continue;
        }
        text += "\n " + attributeName(a->name) + "=\"" + value + "\"";
    }
    return text + "/>\n";
}

std::string modelWith(const Case &c, const std::string &element)
{
    const std::string &name = c.element->name;
    const std::string ioControl =
        name == "IOCONTROL" ? element : "<IOCONTROL OldStyleInputs=\"false\"/>\n";
    std::string global = element;
    if (name != "GLOBAL") {
        const Case g{findElementDescription("GLOBAL"), "", ""};
        global = writeElement(g, Choice(groupsFor(*g.element, "").size(), 0), false);
    }
    const bool early = name == "IOCONTROL" || name == "GLOBAL";
    return "<?xml version=\"1.0\"?>\n<GAITSYMODE>\n" + ioControl + global + test::kSchemaExamplePrelude +
           (early ? "" : element) + "</GAITSYMODE>\n";
}

// Records the attributes the parser asks the element under test for.
class Recorder : public AttributeObserver {
public:
    Recorder(std::string element, std::string id)
        : m_element(std::move(element)), m_id(std::move(id))
    {
    }

    void attributeAsked(const AttributeRequest &request) override
    {
        if (request.element != m_element || request.id != m_id)
            return;
        asked.insert(request.attribute);
        types.insert(request.type);
        straps.insert(request.strap);
    }

    std::set<std::string> asked, types, straps;

private:
    std::string m_element, m_id;
};

ModelDescription parseObserved(const std::string &text, AttributeObserver *observer)
{
    ParseOptions options;
    options.attributeObserver = observer;
    return parseModelText(text, "schema.xml", options);
}

// The base choice (the first alternative of every group) and, for each group, each of its
// other alternatives.
std::vector<Choice> choicesOf(const Case &c)
{
    const auto groups = groupsFor(*c.element, c.type, c.strap);
    std::vector<Choice> choices = {Choice(groups.size(), 0)};
    for (size_t g = 0; g < groups.size(); ++g)
        for (size_t k = 1; k < groups[g]->alternatives.size(); ++k) {
            Choice choice(groups.size(), 0);
            choice[g] = k;
            choices.push_back(choice);
        }
    return choices;
}

// Every disagreement between the element's description and the parser, in words.
std::vector<std::string> disagreements(const ElementDescription &element)
{
    std::vector<std::string> problems;
    for (const Case &c : casesOf(element)) {
        std::set<std::string> asked;
        for (const Choice &choice : choicesOf(c)) {
            const std::string text = modelWith(c, writeElement(c, choice, true));
            Recorder recorder(element.name, c.id());
            const ModelDescription model = parseObserved(text, &recorder);
            if (model.diagnostics.hasErrors())
                problems.push_back(c.name() + ": the example model has errors:\n" +
                                   model.diagnostics.formatAll() + text);
            if (!recorder.asked.empty() && (recorder.types != std::set<std::string>{c.type} ||
                                            recorder.straps != std::set<std::string>{c.strap}))
                problems.push_back(c.name() + ": the observer was not told the element's Type "
                                              "and Strap");
            // (a) Every attribute asked for is described for this type.
            for (const auto &name : recorder.asked)
                if (!findAttribute(element, c.type, c.strap, name))
                    problems.push_back(c.name() + ": the parser asks for " + name +
                                       ", which the schema does not describe");
            asked.insert(recorder.asked.begin(), recorder.asked.end());
        }
        // (b) Every attribute described for this type is asked for, in some alternative.
        for (const AttributeDescription *a : attributesFor(element, c.type, c.strap)) {
            const bool read = std::any_of(asked.begin(), asked.end(), [&](const auto &name) {
                return attributeNameMatches(a->name, name);
            });
            if (!read)
                problems.push_back(c.name() + ": the schema describes " + a->name +
                                   ", which the parser never asks for");
        }
    }
    return problems;
}

std::string joined(const std::vector<std::string> &lines)
{
    std::string text;
    for (const auto &line : lines)
        text += line + "\n";
    return text;
}

bool exampleFitsKind(const AttributeDescription &a)
{
    const auto tokens = tokenize(a.example);
    const bool one = tokens.size() == 1;
    auto allNumbers = [&] {
        return !tokens.empty() && std::all_of(tokens.begin(), tokens.end(), [](const auto &t) {
            return parseNumber(t).has_value();
        });
    };
    switch (a.kind) {
    case ValueKind::Identifier:
    case ValueKind::Reference:
        return one && !parseNumber(tokens[0]);
    case ValueKind::Text:
    case ValueKind::FileName:
        return !tokens.empty();
    case ValueKind::Number:
        return one && parseNumber(tokens[0]);
    case ValueKind::NumberOrInfinity:
        return one && parseNumber(tokens[0], true);
    case ValueKind::PositiveNumber:
        return one && parseNumber(tokens[0]) && *parseNumber(tokens[0]) > 0;
    case ValueKind::Angle:
        return one && parseAngleToken(tokens[0]);
    case ValueKind::Integer:
        return one && parseNumber(tokens[0]) &&
               *parseNumber(tokens[0]) == double(int(*parseNumber(tokens[0])));
    case ValueKind::Boolean:
        return parseBoolean(a.example).has_value();
    case ValueKind::Restitution:
        return parseBoolean(a.example) || (one && parseNumber(tokens[0]));
    case ValueKind::Choice:
        return std::find(a.words.begin(), a.words.end(), a.example) != a.words.end();
    case ValueKind::Vector3:
        return tokens.size() == 3 && allNumbers();
    case ValueKind::NumberList:
        return allNumbers() && (a.count == 0 || int(tokens.size()) == a.count);
    case ValueKind::Point:
    case ValueKind::Direction:
        return tokens.size() == 3 || tokens.size() == 4;
    case ValueKind::Orientation:
        return tokens.size() == 4 || tokens.size() == 5;
    }
    return false;
}

} // namespace

class TestAttributeSchema : public QObject {
    Q_OBJECT

private slots:
    void everyElementOfTheManualIsDescribed()
    {
        for (const char *name : {"STATE", "IOCONTROL", "GLOBAL", "INTERFACE", "ENVIRONMENT",
                                 "BODY", "MARKER", "JOINT", "GEOM", "MUSCLE", "DATATARGET",
                                 "REPORTER", "CONTROLLER", "DRIVER", "WAREHOUSE"})
            QVERIFY2(findElementDescription(name), name);
        size_t attributes = 0;
        for (const auto &e : elementDescriptions())
            attributes += e.attributes.size();
        qInfo("%zu elements, %zu attribute rows", elementDescriptions().size(), attributes);
    }

    void parserAndSchemaAskForTheSameAttributes()
    {
        std::vector<std::string> problems;
        for (const auto &e : elementDescriptions()) {
            auto p = disagreements(e);
            problems.insert(problems.end(), p.begin(), p.end());
        }
        QVERIFY2(problems.empty(), joined(problems).c_str());
    }

    void checkFailsWhenAnAttributeIsLeftOutOfTheTable()
    {
        ElementDescription geom = *findElementDescription("GEOM");
        QVERIFY(disagreements(geom).empty());
        std::erase_if(geom.attributes, [](const auto &a) { return a.name == "Mu"; });
        const std::string problems = joined(disagreements(geom));
        QVERIFY2(problems.find("asks for Mu, which the schema does not describe") !=
                     std::string::npos,
                 problems.c_str());
    }

    void checkFailsWhenTheTableDescribesAnUnreadAttribute()
    {
        ElementDescription joint = *findElementDescription("JOINT");
        joint.attributes.push_back({"Colour", ValueKind::Text, Presence::Optional, "red", "",
                                    "", "Not read by anyone", {"Hinge"}});
        const std::string problems = joined(disagreements(joint));
        QVERIFY2(problems.find("Type=\"Hinge\": the schema describes Colour, which the parser "
                               "never asks for") != std::string::npos,
                 problems.c_str());
        QVERIFY2(problems.find("Ball") == std::string::npos, problems.c_str());
    }

    void checkFailsWhenAnAttributeHasTheWrongType()
    {
        ElementDescription joint = *findElementDescription("JOINT");
        for (auto &a : joint.attributes)
            if (a.name == "HingeAxis")
                a.types = {"Universal"};
        const std::string problems = joined(disagreements(joint));
        QVERIFY2(problems.find("Type=\"Hinge\": the parser asks for HingeAxis") !=
                     std::string::npos,
                 problems.c_str());
    }

    // With the attributes a dialog always writes (and no optional ones) the element is valid;
    // without any one Required attribute, or without every alternative of a required group,
    // it is refused; without one that only GaitSym 2014 required, it is still valid.
    void requiredAttributesAreExactlyTheOnesTheParserNeeds()
    {
        std::vector<std::string> problems;
        for (const auto &e : elementDescriptions())
            for (const Case &c : casesOf(e)) {
                const Choice base(groupsFor(e, c.type, c.strap).size(), 0);
                const std::string minimal = modelWith(c, writeElement(c, base, false));
                const ModelDescription model = parseModelText(minimal, "schema.xml", {});
                if (model.diagnostics.hasErrors())
                    problems.push_back(c.name() + ": the always-written attributes are not "
                                                  "enough:\n" +
                                       model.diagnostics.formatAll());
                auto refused = [&](const std::set<std::string> &names) {
                    const std::string text =
                        modelWith(c, writeElement(c, base, false, names));
                    return parseModelText(text, "schema.xml", {}).diagnostics.hasErrors();
                };
                for (const AttributeDescription *a : attributesFor(e, c.type, c.strap)) {
                    if (isRequired(*a) && !refused({a->name}))
                        problems.push_back(c.name() + ": " + a->name +
                                           " is described as required, but the parser accepts "
                                           "the element without it");
                    if (a->presence == Presence::RequiredIn2014 && refused({a->name}))
                        problems.push_back(c.name() + ": " + a->name +
                                           " is described as optional here, but the parser "
                                           "refuses the element without it");
                }
                for (const AttributeGroup *g : groupsFor(e, c.type, c.strap)) {
                    std::set<std::string> all;
                    for (const auto &alternative : g->alternatives)
                        all.insert(alternative.begin(), alternative.end());
                    if (g->presence == Presence::Required && !refused(all))
                        problems.push_back(c.name() + ": the group \"" + g->help +
                                           "\" is described as required, but the parser "
                                           "accepts the element without it");
                }
            }
        QVERIFY2(problems.empty(), joined(problems).c_str());
    }

    void examplesAndDefaultsFitTheirKind()
    {
        std::vector<std::string> problems;
        for (const auto &e : elementDescriptions()) {
            for (const auto &a : e.attributes) {
                const std::string where = e.name + " " + a.name;
                if (!exampleFitsKind(a))
                    problems.push_back(where + ": the example \"" + a.example +
                                       "\" is not a " + valueKindName(a.kind));
                if (a.help.empty() || a.help.size() > 100)
                    problems.push_back(where + ": the help is not one short line");
                if ((a.kind == ValueKind::Choice || a.kind == ValueKind::Reference) &&
                    a.words.empty())
                    problems.push_back(where + ": no allowed words or element kinds");
                if (a.kind == ValueKind::Choice && !a.defaultValue.empty() &&
                    std::find(a.words.begin(), a.words.end(), a.defaultValue) == a.words.end())
                    problems.push_back(where + ": the default is not one of the words");
                if (isRequired(a) && !a.defaultValue.empty())
                    problems.push_back(where + ": a required attribute has a default");
                for (const auto &t : a.types)
                    if (std::find(e.types.begin(), e.types.end(), t) == e.types.end())
                        problems.push_back(where + ": unknown Type " + t);
                for (const auto &s : a.straps)
                    if (std::find(e.straps.begin(), e.straps.end(), s) == e.straps.end())
                        problems.push_back(where + ": unknown Strap " + s);
            }
            for (const auto &g : e.groups)
                for (const auto &alternative : g.alternatives)
                    for (const auto &name : alternative)
                        for (const Case &c : casesOf(e))
                            if (appliesToCase(g, c) &&
                                !findAttribute(e, c.type, c.strap, attributeName(name)))
                                problems.push_back(e.name + ": group member " + name +
                                                   " is not described for " + c.name());
        }
        QVERIFY2(problems.empty(), joined(problems).c_str());
    }

    void attributeNamesWithANumber()
    {
        QVERIFY(attributeNameMatches("ViaPoint#", "ViaPoint0"));
        QVERIFY(attributeNameMatches("ViaPoint#", "viapoint12"));
        QVERIFY(attributeNameMatches("ViaPoint#BodyID", "ViaPoint3BodyID"));
        QVERIFY(!attributeNameMatches("ViaPoint#", "ViaPoint"));
        QVERIFY(!attributeNameMatches("ViaPoint#", "ViaPointX"));
        QVERIFY(!attributeNameMatches("ViaPoint#BodyID", "ViaPoint0"));
        QVERIFY(attributeNameMatches("HingeAxis", "hingeaxis"));
        QCOMPARE(attributeName("ViaPointBody#", 2), std::string("ViaPointBody2"));
    }

    void observerLeavesTheParseUnchanged()
    {
        const Case c{findElementDescription("MUSCLE"), "MinettiAlexanderComplete", "NPoint"};
        // An unknown attribute and a bad value, so that there is something to report.
        std::string element = writeElement(c, choicesOf(c).front(), true);
        element.insert(element.size() - 3, " Colour=\"red\"");
        element.replace(element.find("PCA=\"0.001\""), 11, "PCA=\"-1\"");
        const std::string text = modelWith(c, element);
        Recorder recorder("MUSCLE", c.id());
        const ModelDescription observed = parseObserved(text, &recorder);
        const ModelDescription plain = parseModelText(text, "schema.xml", {});
        QVERIFY(observed.diagnostics.hasErrors());
        QCOMPARE(observed.diagnostics.formatAll(), plain.diagnostics.formatAll());
        QVERIFY(recorder.asked.count("ViaPoint0"));
    }

private:
    static bool appliesToCase(const AttributeGroup &g, const Case &c)
    {
        const auto groups = groupsFor(*c.element, c.type, c.strap);
        return std::find(groups.begin(), groups.end(), &g) != groups.end();
    }
};

GAITSYM_REGISTER_TEST(TestAttributeSchema)
#include "tst_attributeschema.moc"
