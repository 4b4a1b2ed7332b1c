// SPDX-License-Identifier: GPL-3.0-or-later
// The pieces of a batch that need no process (batch/ResultsFile.h, ResultMessage.h,
// Evaluator.h): a results line's columns and numbers, a results file read back to continue it
// (a line cut short is dropped, other inputs refused), the rows put in order, a result carried
// through its message bytes unchanged, and an evaluation's end reasons.
#include "TestRegistry.h"

#include "batch/Evaluator.h"
#include "batch/ResultMessage.h"
#include "batch/ResultsFile.h"

#include <QCryptographicHash>
#include <QFile>
#include <QTemporaryDir>

#include <cmath>
#include <cstring>
#include <limits>

using namespace gaitsym;

namespace {

bool writeFile(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

QByteArray readFile(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

const std::string kComment = resultsComment(std::string(64, 'a'), std::string(64, 'b'), "model");

QByteArray head()
{
    return QByteArray::fromStdString(kComment + "\n" + kResultsHeader + "\n");
}

// A model that slides a body at the genome's speed for 0.1 s of 1e-3 s steps.
const char *kSlider = R"(<?xml version="1.0"?>
<GAITSYMODE>
<IOCONTROL OldStyleInputs="false"/>
<GLOBAL GravityVector="0 0 -9.81" IntegrationStepSize="1e-3" ERP="0.2" CFM="1e-10"
 ContactMaxCorrectingVel="100" ContactSurfaceLayer="0.001" AllowInternalCollisions="false" BMR="0"
 TimeLimit="0.1" DistanceTravelledBodyID="Bob" FitnessType="DistanceTravelled"/>
<BODY ID="Bob" Mass="[[g(1)]]" MOI="0.1 0.1 0.1 0 0 0" Position="0 0 1" Quaternion="1 0 0 0"
 LinearVelocity="[[g(0)]] 0 0" AngularVelocity="0 0 0"/>
<JOINT ID="Rail" Type="Slider" Body1ID="Bob" Body2ID="World" SliderAxis="World 1 0 0"/>
</GAITSYMODE>
)";

} // namespace

class TestBatchResults : public QObject {
    Q_OBJECT

private slots:
    void aLineHasEightColumnsAndExactNumbers()
    {
        EvaluationResult r;
        r.fitness = 0.1;
        r.endReason = "time_limit";
        r.simulationTime = 1.0 / 3.0;
        r.steps = 1001;
        r.mechanicalEnergy = 2.5;
        r.metabolicEnergy = -0.0;
        r.message = "a\tb\nc\rd";
        const QByteArray line = QByteArray::fromStdString(resultLine(7, r));
        QCOMPARE(line, QByteArray("7\t0.10000000000000001\ttime_limit\t0.33333333333333331\t1001\t"
                                  "2.5\t-0\ta b c d\n"));
        QCOMPARE(line.split('\t')[3].toDouble(), 1.0 / 3.0);
        r.fitness = std::numeric_limits<double>::quiet_NaN();
        QVERIFY(resultLine(1, r).find("1\tnan\t") == 0);
    }

    void aContinuedFileKeepsItsCompleteLines()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("r.tsv");
        const QByteArray rows = "3\t1\ttime_limit\t1\t10\t0\t0\t\n1\t2\ttime_limit\t1\t10\t0\t0\t\n";
        QVERIFY(writeFile(path, head() + rows + "2\t0.5\ttime_li"));
        ExistingResults existing;
        std::string error;
        QVERIFY2(readExistingResults(path.toStdString(), kComment, 5, existing, error),
                 error.c_str());
        QVERIFY(existing.exists);
        QCOMPARE(existing.rows, (std::set<int>{1, 3}));
        // The cut line is not counted: the file is truncated to here before appending.
        QCOMPARE(existing.completeBytes, (long long)(head().size() + rows.size()));

        // Made but empty, or only part of its comment: started again.
        QVERIFY(writeFile(path, QByteArray::fromStdString(kComment.substr(0, 20))));
        QVERIFY(readExistingResults(path.toStdString(), kComment, 5, existing, error));
        QVERIFY(existing.rows.empty());
        QCOMPARE(existing.completeBytes, 0LL);
        QVERIFY(readExistingResults(dir.filePath("none.tsv").toStdString(), kComment, 5,
                                    existing, error));
        QVERIFY(!existing.exists);
    }

    void otherInputsAndBrokenFilesAreRefused()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("r.tsv");
        ExistingResults existing;
        std::string error;
        const std::string other =
            resultsComment(std::string(64, 'a'), std::string(64, 'c'), "model");
        QVERIFY(writeFile(path, head()));
        QVERIFY(!readExistingResults(path.toStdString(), other, 5, existing, error));
        QVERIFY2(error.find(path.toStdString() + ":1: this results file was not made from the "
                                                 "same template") == 0,
                 error.c_str());
        QVERIFY(writeFile(path, head() + "6\t1\tx\t0\t0\t0\t0\t\n"));
        QVERIFY(!readExistingResults(path.toStdString(), kComment, 5, existing, error));
        QVERIFY2(error.find(":3: this line is not a result of one of the population's 5 rows") !=
                     std::string::npos,
                 error.c_str());
        QVERIFY(writeFile(path, head() + "2\t1\tx\t0\t0\t0\t0\t\n2\t1\tx\t0\t0\t0\t0\t\n"));
        QVERIFY(!readExistingResults(path.toStdString(), kComment, 5, existing, error));
        QVERIFY(error.find(":4: row 2 is in the file twice") != std::string::npos);
        QVERIFY(writeFile(path, QByteArray::fromStdString(kComment) + "\nrow\tscore\n"));
        QVERIFY(!readExistingResults(path.toStdString(), kComment, 5, existing, error));
        QVERIFY(error.find(":2: the second line is not the results header") != std::string::npos);
    }

    void finishedFilesAreInRowOrder()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("r.tsv");
        QVERIFY(writeFile(path, head() + "10\ta\n2\tb\n1\tc\n"));
        std::string error;
        QVERIFY(sortResultsFile(path.toStdString(), error));
        QCOMPARE(readFile(path), head() + "1\tc\n2\tb\n10\ta\n");
    }

    void aResultSurvivesItsMessage()
    {
        ResultMessage m;
        m.index = 41;
        m.result.fitness = -0.1234567890123456789;
        m.result.simulationTime = 3.0000000000019065;
        m.result.steps = 30000;
        m.result.mechanicalEnergy = 1e300;
        m.result.metabolicEnergy = std::numeric_limits<double>::denorm_min();
        m.result.endReason = "abort";
        m.result.message = std::string("with a \0 inside", 15);
        m.result.failed = true;
        const std::vector<char> bytes = encodeResult(m);
        const auto back = decodeResult(bytes.data(), bytes.size());
        QVERIFY(back);
        QCOMPARE(back->index, 41);
        QVERIFY(std::memcmp(&back->result.fitness, &m.result.fitness, sizeof(double)) == 0);
        QCOMPARE(back->result.simulationTime, m.result.simulationTime);
        QCOMPARE(back->result.steps, 30000LL);
        QCOMPARE(back->result.metabolicEnergy, m.result.metabolicEnergy);
        QCOMPARE(back->result.message, m.result.message);
        QCOMPARE(back->result.endReason, std::string("abort"));
        QVERIFY(back->result.failed);
        // A message cut short, or with bytes after it, is not a result.
        QVERIFY(!decodeResult(bytes.data(), bytes.size() - 1));
        std::vector<char> longer = bytes;
        longer.push_back(0);
        QVERIFY(!decodeResult(longer.data(), longer.size()));
    }

    void anEvaluationGivesTheRunsNumbersOrItsFailure()
    {
        DiagnosticList diagnostics;
        const GenomeTemplate t = GenomeTemplate::fromText(kSlider, "slider.xml", diagnostics);
        QVERIFY(t.usable());
        const Evaluator evaluator(t, EvaluatorSettings{});
        // 2 m/s along the rail for as many steps as it takes to pass 0.1 s.
        const std::vector<double> genes = {2, 1.5};
        const EvaluationResult r = evaluator.evaluate(genes);
        QVERIFY(!r.failed);
        QCOMPARE(r.endReason, std::string("time_limit"));
        QVERIFY(std::abs(r.fitness - 2 * r.simulationTime) < 1e-12);
        QVERIFY(std::abs(r.simulationTime - r.steps * 1e-3) < 1e-12);
        // No muscle, so no muscle work: the mechanical energy is 0.
        QVERIFY(std::abs(r.mechanicalEnergy) < 1e-9);
        // The same genome again gives the same numbers bit for bit.
        const EvaluationResult again = evaluator.evaluate(genes);
        QVERIFY(std::memcmp(&again.fitness, &r.fitness, sizeof(double)) == 0);

        const EvaluationResult missing = evaluator.evaluate(std::vector<double>{2});
        QVERIFY(missing.failed && std::isnan(missing.fitness));
        QCOMPARE(missing.endReason, std::string("substitution_error"));
        QVERIFY2(missing.message.find("slider.xml:7:") == 0, missing.message.c_str());
        const EvaluationResult negative = evaluator.evaluate(std::vector<double>{2, -1});
        QVERIFY(negative.failed);
        QVERIFY2(negative.endReason == "parse_error" || negative.endReason == "build_error",
                 negative.endReason.c_str());
        QVERIFY2(negative.message.find("slider.xml:7:") != std::string::npos &&
                     negative.message.find("Mass") != std::string::npos,
                 negative.message.c_str());
    }
};

GAITSYM_REGISTER_TEST(TestBatchResults)
#include "tst_batchresults.moc"
