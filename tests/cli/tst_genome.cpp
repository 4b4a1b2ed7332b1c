// SPDX-License-Identifier: GPL-3.0-or-later
// Genome templates on the command line: `gaitsym -m template.xml -c genome.txt -s score.bin`,
// as GaitSym 2014's optimisation scripts call it, gives bit for bit the score of the same
// genome substituted by hand; `-c template.xml --genome genome.txt` is the same run; problems
// in the template, the genome and the filled-in model are located in their files.
#include "CliTestSupport.h"
#include "TestRegistry.h"

#include <QCryptographicHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>

using namespace clitest;

namespace {

QString e17(double v)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.17e", v);
    return QString::fromLatin1(buffer);
}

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

QString hopper()
{
    return QString::fromUtf8(readFile(GAITSYM_EXAMPLES_DIR "/hopper.xml"));
}

// The genes of the test genome: a driver's timing and values and the time limit.
const double kGenes[] = {0.1719, 0.0984, 0.9, 0.4, 0.703};

// The bundled hopper with some of its numbers as expressions of kGenes (`text` false) or as
// those expressions' values printed with %.17e, the hand substitution.
QString hopperWith(bool placeholders)
{
    QString text = hopper();
    const QString pairs = "DurationValuePairs=\"0.1719 0.000 0.1968 0.703 0.3770 0.458\"";
    const QString newPairs =
        placeholders ? "DurationValuePairs=\"[[g(0)]] 0.000 [[ g(1) * 2 ]] [[v(4)]] 0.3770 "
                       "[[if(g(2) > 0.5, 0.458, 0.1)]]\""
                     : "DurationValuePairs=\"" + e17(kGenes[0]) + " 0.000 " + e17(kGenes[1] * 2) +
                           " " + e17(kGenes[4]) + " 0.3770 " + e17(0.458) + "\"";
    const qsizetype at = text.indexOf(pairs);
    if (at < 0)
        return {};
    text.replace(at, pairs.size(), newPairs);
    // A short run, with a placeholder over two lines.
    text.replace("TimeLimit=\"3\"", placeholders ? "TimeLimit=\"[[ 0 +\n g(3) ]]\""
                                                 : "TimeLimit=\"" + e17(0 + kGenes[3]) + "\"");
    return text;
}

QByteArray genomeFile()
{
    QByteArray text = "-1\n5\n";
    for (double g : kGenes)
        text += e17(g).toLatin1() + "\t0\t1\t0.05\n";
    text += "0.5\t0\t0\t0\t0\n"; // the GA's fitness line, not read
    return text;
}

} // namespace

class TestGenomeCli : public QObject {
    Q_OBJECT

private slots:
    void templateScoreMatchesTheHandSubstitutionBitForBit()
    {
        QTemporaryDir dir;
        QVERIFY(writeFile(dir.filePath("template.xml"), hopperWith(true).toUtf8()));
        QVERIFY(writeFile(dir.filePath("hand.xml"), hopperWith(false).toUtf8()));
        QVERIFY(writeFile(dir.filePath("genome.txt"), genomeFile()));

        const Run hand = runGaitsym({"-c", "hand.xml", "-s", "hand.bin"}, dir.path());
        QVERIFY2(hand.exitCode == 0, qPrintable(hand.err));
        const Run m =
            runGaitsym({"-m", "template.xml", "-c", "genome.txt", "-s", "score.bin"}, dir.path());
        QVERIFY2(m.exitCode == 0, qPrintable(m.err));
        const Run genome = runGaitsym(
            {"-c", "template.xml", "--genome", "genome.txt", "-s", "genome.bin"}, dir.path());
        QVERIFY2(genome.exitCode == 0, qPrintable(genome.err));

        const QByteArray expected = readFile(dir.filePath("hand.bin"));
        QCOMPARE(expected.size(), 8);
        QCOMPARE(readFile(dir.filePath("score.bin")), expected);
        QCOMPARE(readFile(dir.filePath("genome.bin")), expected);
        // The substitution changed the run: the time limit is the genome's.
        const QString summary = lastSummaryLine(m.err);
        QVERIFY2(summaryValue(summary, "Time:") < 0.41, qPrintable(summary));
        const QString handSummary = lastSummaryLine(hand.err);
        for (const char *key : {"Time:", "Steps:", "Score:", "Energy:"})
            QCOMPARE(summaryValue(summary, key), summaryValue(handSummary, key));
    }

    void theSummaryNamesTheGenome()
    {
        QTemporaryDir dir;
        QVERIFY(writeFile(dir.filePath("template.xml"), hopperWith(true).toUtf8()));
        QVERIFY(writeFile(dir.filePath("genome.txt"), genomeFile()));
        const Run r = runGaitsym(
            {"-m", "template.xml", "-c", "genome.txt", "--summary", "run.json"}, dir.path());
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QJsonObject o = QJsonDocument::fromJson(readFile(dir.filePath("run.json"))).object();
        QVERIFY(o["model_path"].toString().endsWith("template.xml"));
        const QJsonObject g = o["genome"].toObject();
        QVERIFY(g["path"].toString().endsWith("genome.txt"));
        QCOMPARE(g["type"].toInt(), -1);
        QCOMPARE(
            g["sha256"].toString(),
            QString(QCryptographicHash::hash(genomeFile(), QCryptographicHash::Sha256).toHex()));
        const QJsonArray values = g["values"].toArray();
        QCOMPARE(values.size(), qsizetype(5));
        for (int i = 0; i < 5; ++i)
            QCOMPARE(values[i].toDouble(), kGenes[i]);
    }

    void templateProblemsAreLocated()
    {
        QTemporaryDir dir;
        QString text = hopperWith(true);
        text.replace("[[v(4)]]", "[[ g(7) ]]");
        QVERIFY(writeFile(dir.filePath("template.xml"), text.toUtf8()));
        QVERIFY(writeFile(dir.filePath("genome.txt"), genomeFile()));
        const Run r =
            runGaitsym({"-m", "template.xml", "-c", "genome.txt", "-s", "score.bin"}, dir.path());
        QCOMPARE(r.exitCode, 1);
        // The line and column of g in the template.
        const qsizetype at = text.indexOf("g(7)");
        const int line = int(text.left(at).count('\n')) + 1;
        const int column = int(at - text.lastIndexOf('\n', at));
        const QString where = QString("template.xml:%1:%2: error: [[ g(7) ]]: g(...) asks for gene "
                                      "7, and the genome has 5 genes")
                                  .arg(line)
                                  .arg(column);
        QVERIFY2(r.err.contains(where), qPrintable(where + "\n" + r.err));
        QVERIFY(r.err.contains("the model was not run"));
        QVERIFY(!QFile::exists(dir.filePath("score.bin")));

        // A [[ with no ]] after it, on the last line.
        text = hopperWith(true) + "<!-- [[ g(0) -->\n";
        QVERIFY(writeFile(dir.filePath("open.xml"), text.toUtf8()));
        const Run open = runGaitsym({"-c", "open.xml", "--genome", "genome.txt"}, dir.path());
        QCOMPARE(open.exitCode, 1);
        const QString openAt =
            QString("open.xml:%1:6: error: this [[ has no ]] after it").arg(text.count('\n'));
        QVERIFY2(open.err.contains(openAt), qPrintable(openAt + "\n" + open.err));
    }

    void genomeProblemsAreLocated()
    {
        QTemporaryDir dir;
        QVERIFY(writeFile(dir.filePath("template.xml"), hopperWith(true).toUtf8()));
        QVERIFY(writeFile(dir.filePath("genome.txt"), "-1\n5\n0.17 0 1 0.05\n0.09 0 1 x\n"));
        const Run r = runGaitsym({"-m", "template.xml", "-c", "genome.txt"}, dir.path());
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("genome.txt:4:10: error: gene g(1): expected its mutation "
                                "standard deviation (a number), found \"x\""),
                 qPrintable(r.err));
        const Run missing = runGaitsym({"-m", "template.xml", "-c", "none.txt"}, dir.path());
        QCOMPARE(missing.exitCode, 1);
        QVERIFY(missing.err.contains("none.txt: error: cannot open the genome file"));
    }

    void aModelErrorAfterSubstitutionIsLocatedInTheTemplate()
    {
        QTemporaryDir dir;
        QString text = hopperWith(true);
        // A value that is no number once filled in: the model's own error, at the [[ of it.
        text.replace("[[v(4)]]", "[[1/0]]");
        QVERIFY(writeFile(dir.filePath("template.xml"), text.toUtf8()));
        QVERIFY(writeFile(dir.filePath("genome.txt"), genomeFile()));
        const Run r = runGaitsym({"-m", "template.xml", "-c", "genome.txt"}, dir.path());
        QCOMPARE(r.exitCode, 1);
        const qsizetype at = text.indexOf("DurationValuePairs=\"[[g(0)]]");
        const int line = int(text.left(at).count('\n')) + 1;
        QVERIFY2(r.err.contains(QString("template.xml:%1:").arg(line)), qPrintable(r.err));
        QVERIFY2(r.err.contains("DurationValuePairs"), qPrintable(r.err));
    }

    void typeMinusTwoGenomesWarn()
    {
        QTemporaryDir dir;
        QVERIFY(writeFile(dir.filePath("template.xml"), hopperWith(true).toUtf8()));
        QByteArray genome = "-2\n5\n";
        for (double g : kGenes)
            genome += e17(g).toLatin1() + " 0 1 0.05 1\n";
        QVERIFY(writeFile(dir.filePath("genome.txt"), genome));
        const Run r =
            runGaitsym({"-m", "template.xml", "-c", "genome.txt", "-s", "s.bin"}, dir.path());
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(r.err.contains("genome.txt:1:1: warning: genome type -2"));
        QCOMPARE(
            runGaitsym({"-m", "template.xml", "-c", "genome.txt", "--strict"}, dir.path()).exitCode,
            1);
    }

    void optionsAreCheckedAndListed()
    {
        const Run help = runGaitsym({"--help"});
        QCOMPARE(help.exitCode, 0);
        QVERIFY(help.out.contains("-m,  --ModelConfigFile FILE"));
        QVERIFY(help.out.contains("--genome FILE"));
        QVERIFY(help.out.contains("gaitsym -m TEMPLATE.xml -c GENOME.txt"));
        const Run noGenome = runGaitsym({"-m", "template.xml"});
        QCOMPARE(noGenome.exitCode, 1);
        QVERIFY(noGenome.err.contains("give the genome file with -c GENOME"));
        const Run both = runGaitsym({"-m", "t.xml", "-c", "g.txt", "--genome", "g.txt"});
        QCOMPARE(both.exitCode, 1);
        QVERIFY(both.err.contains("not both"));
        const Run noTemplate = runGaitsym({"--genome", "g.txt"});
        QCOMPARE(noTemplate.exitCode, 1);
        QVERIFY(noTemplate.err.contains("--genome needs the genome template as -c TEMPLATE"));
        QCOMPARE(runGaitsym({"-m"}).exitCode, 1);
    }
};

GAITSYM_REGISTER_TEST(TestGenomeCli)
#include "tst_genome.moc"
