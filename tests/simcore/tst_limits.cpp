// SPDX-License-Identifier: GPL-3.0-or-later
// Input limits of the XML reader: the lengths of names, IDs and values, each a located error
// that says which option raises it, and the nesting depth (read without recursion).
#include "TestModels.h"
#include "TestRegistry.h"

using namespace gaitsym;
using namespace gaitsym::test;

namespace {

const char *kBall =
    R"xml(<BODY ID="Ball" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="0 0 1" Quaternion="1 0 0 0"
 LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
)xml";

std::string bodyWithId(const std::string &id)
{
    std::string text = kBall;
    text.replace(text.find("\"Ball\""), 6, "\"" + id + "\"");
    return text;
}

ModelDescription parseWith(const std::string &text, const ParseLimits &limits)
{
    ParseOptions options;
    options.limits = limits;
    return parseModelText(text, "test.xml", options);
}

} // namespace

class TestLimits : public QObject {
    Q_OBJECT

private slots:
    void defaultLengthLimitsAreStated()
    {
        const ParseLimits limits;
        QCOMPARE(limits.maxNameLength, 256LL);
        QCOMPARE(limits.maxIdLength, 256LL);
        QCOMPARE(limits.maxValueLength, 64LL * 1024 * 1024);
    }

    void overlongElementNameIsALocatedError()
    {
        const auto d = parse(model("<" + std::string(257, 'A') + " Foo=\"1\"/>\n"));
        QVERIFY2(contains(d, "test.xml:5:1: error: " + std::string(32, 'A') +
                                 "...: the element name is 257 bytes long, over the limit of 256 "
                                 "bytes (raise it with --max-name-length)"),
                 d.diagnostics.formatAll().c_str());
        // At the limit, it is only an unknown element.
        const auto atLimit = parse(model(kBall + ("<" + std::string(256, 'A') + "/>\n")));
        QVERIFY2(!atLimit.diagnostics.hasErrors(), atLimit.diagnostics.formatAll().c_str());
    }

    void overlongAttributeNameIsALocatedError()
    {
        std::string text = kBall;
        text.replace(text.find("Mass="), 0, std::string(300, 'X') + "=\"2\" ");
        const auto d = parse(model(text));
        QVERIFY2(contains(d, "test.xml:5:17: error: BODY \"Ball\" attribute " +
                                 std::string(32, 'X') +
                                 "...: the attribute name is 300 bytes long, over the limit of "
                                 "256 bytes (raise it with --max-name-length)"),
                 d.diagnostics.formatAll().c_str());
        ParseLimits raised;
        raised.maxNameLength = 300;
        const auto ok = parseWith(model(text), raised);
        QVERIFY2(!ok.diagnostics.hasErrors(), ok.diagnostics.formatAll().c_str());
    }

    void overlongIdAndReferenceAreLocatedErrors()
    {
        const std::string longId(257, 'b');
        const auto d = parse(model(bodyWithId(longId)));
        QVERIFY2(contains(d, "test.xml:5:7: error: BODY \"" + std::string(32, 'b') +
                                 "...\" attribute ID: the ID is 257 bytes long, over the limit "
                                 "of 256 bytes (raise it with --max-id-length)"),
                 d.diagnostics.formatAll().c_str());
        // A reference to an ID is limited too, and reported on its own attribute.
        const auto reference = parse(model(
            kBall +
            ("<JOINT ID=\"Pin\" Type=\"Hinge\" Body1ID=\"" + longId +
             "\" Body2ID=\"World\" HingeAnchor=\"World 0 0 1\" HingeAxis=\"World 0 1 0\"/>\n")));
        QVERIFY2(contains(reference, "test.xml:7:30: error: JOINT \"Pin\" attribute Body1ID: the "
                                     "referenced ID is 257 bytes long"),
                 reference.diagnostics.formatAll().c_str());
        // 256 bytes load, and the limit is counted in bytes of UTF-8 (é takes two).
        const std::string atLimit(256, 'b');
        const auto ok = parse(model(
            kBall + bodyWithId(atLimit) + "<JOINT ID=\"Pin\" Type=\"Hinge\" Body1ID=\"" + atLimit +
            "\" Body2ID=\"World\" HingeAnchor=\"World 0 0 1\" HingeAxis=\"World 0 1 0\"/>\n"));
        QVERIFY2(!ok.diagnostics.hasErrors(), ok.diagnostics.formatAll().c_str());
        std::string accents;
        for (int i = 0; i < 129; ++i)
            accents += "\xc3\xa9";
        const auto wide = parse(model(bodyWithId(accents)));
        QVERIFY2(contains(wide, "the ID is 258 bytes long"), wide.diagnostics.formatAll().c_str());
        ParseLimits raised;
        raised.maxIdLength = 1000;
        const auto raisedOk = parseWith(model(kBall + bodyWithId(longId)), raised);
        QVERIFY2(!raisedOk.diagnostics.hasErrors(), raisedOk.diagnostics.formatAll().c_str());
    }

    void overlongValueIsALocatedError()
    {
        ParseLimits limits;
        limits.maxValueLength = 64;
        std::string text = kBall;
        const std::string position = "0 0 1" + std::string(70, ' ');
        text.replace(text.find("\"0 0 1\""), 7, "\"" + position + "\"");
        const auto d = parseWith(model(text), limits);
        QVERIFY2(contains(d, "test.xml:5:50: error: BODY \"Ball\" attribute Position: the value is "
                             "75 bytes long, over the limit of 64 bytes (raise it with "
                             "--max-value-length)"),
                 d.diagnostics.formatAll().c_str());
        QCOMPARE(d.diagnostics.errorCount(), 1);
        QVERIFY(!parse(model(text)).diagnostics.hasErrors());
    }

    void nestingDeeperThan64LevelsIsAnError()
    {
        // GAITSYMODE is level 1 and its elements level 2; 64 levels are read (with a warning
        // about the nested elements), 65 are refused on the line of the 65th.
        auto nested = [](int levels) {
            std::string open, close;
            for (int i = 2; i < levels; ++i) {
                open += "<Deep>\n";
                close += "</Deep>\n";
            }
            return model(kBall + ("<Extra>\n" + open + close + "</Extra>\n"));
        };
        const auto ok = parse(nested(64));
        QVERIFY2(!ok.diagnostics.hasErrors(), ok.diagnostics.formatAll().c_str());
        QVERIFY(contains(ok, "nested elements are not part of the GAITSYMODE format"));
        const auto deep = parse(nested(65));
        QVERIFY2(contains(deep, "test.xml:70:1: error: Deep: elements are nested more than 64 "
                                "levels deep"),
                 deep.diagnostics.formatAll().c_str());
        // A hostile depth stops at the same level: the reader keeps no stack of its own beyond
        // the open elements and does not recurse.
        const auto hostile = parse(nested(200000));
        QVERIFY(contains(hostile, "test.xml:70:1: error: Deep: elements are nested more than 64"));
    }
};

GAITSYM_REGISTER_TEST(TestLimits)
#include "tst_limits.moc"
