// SPDX-License-Identifier: GPL-3.0-or-later
// File ▸ Open Optimisation Folder… (app/gui/OptimisationDock.h), driven as a user drives it: an
// output folder of `gaitsym optimise` opened through the menu, its convergence plotted, the plot
// following the log as the run appends to it, and a generation's best model loaded and run
// through the window's actions.
#include "BallModel.h"
#include "GuiTestSupport.h"
#include "MainWindow.h"
#include "ModelDocument.h"
#include "OptimisationDock.h"

#include <QLabel>
#include <QLineSeries>
#include <QListWidget>
#include <QMimeData>
#include <QProcess>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <limits>

using namespace gaitsym;
using namespace gaitsym::gui;
using namespace gaitsym::gui::test;

namespace {

const QString kTwoBody = GAITSYM_TESTS_DIR "/gui/data/two-body-hinge.xml";

const QByteArray kLogStart = "# gaitsym optimise\n"
                             "# template: /data/template.xml\n"
                             "# genome: /data/start.txt\n"
                             "# algorithm: cmaes\n"
                             "# seed: 7\n"
                             "# score: maximised (pagmo minimises its negative)\n"
                             "generation\tevaluations\tbest\tmean\tworst\telapsed_s\n";

QByteArray row(int generation, long long evaluations, double best, double mean, double worst,
               double elapsed)
{
    return QString("%1\t%2\t%3\t%4\t%5\t%6\n")
        .arg(generation)
        .arg(evaluations)
        .arg(best, 0, 'g', 17)
        .arg(mean, 0, 'g', 17)
        .arg(worst, 0, 'g', 17)
        .arg(elapsed, 0, 'g', 17)
        .toUtf8();
}

bool appendTo(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    return f.open(QIODevice::Append) && f.write(bytes) == bytes.size();
}

// The folder prompt answered with `folder` while `action` is triggered.
bool openFolderThroughMenu(MainWindow &w, const QString &folder)
{
    const FileNamePrompts::Single real = fileNamePrompts().existingFolder;
    fileNamePrompts().existingFolder = [folder](QWidget *, const QString &, const QString &,
                                                const QString &) { return folder; };
    const bool triggered = trigger(w, "Open Optimisation Folder…");
    fileNamePrompts().existingFolder = real;
    return triggered;
}

QList<double> ys(const QLineSeries *series)
{
    QList<double> values;
    for (const QPointF &p : series->points())
        values.append(p.y());
    return values;
}

} // namespace

class TestOptimisation : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;
    QTemporaryDir m_dir;

    OptimisationDock *dock() { return m_window->findChild<OptimisationDock *>("OptimisationDock"); }

private slots:
    void initTestCase()
    {
        m_window = std::make_unique<MainWindow>();
        m_window->resize(1400, 900);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    }

    void cleanupTestCase()
    {
        m_window->editor()->document()->setModified(false);
        m_window.reset();
    }

    // The log's rows, its settings, a row still being written left for later, a failed
    // generation's -inf and nan, and a bad value located by line and column.
    void theLogIsReadRowByRow()
    {
        ConvergenceLog log = readConvergenceLog(kLogStart + row(0, 32, -1.5, -3.25, -7, 0.5) +
                                                    "1\t64\t-1\t-inf\tnan\t1.25\n2\t96\t-0.5",
                                                "c.tsv");
        QVERIFY2(log.error.isEmpty(), qPrintable(log.error));
        QCOMPARE(log.algorithm, QString("cmaes"));
        QCOMPARE(log.seed, QString("7"));
        QCOMPARE(log.templatePath, QString("/data/template.xml"));
        QCOMPARE(log.rows.size(), 2); // generation 2's line has no newline yet
        QCOMPARE(log.rows[0].evaluations, 32);
        QCOMPARE(log.rows[0].mean, -3.25);
        QCOMPARE(log.rows[0].worst, -7.0);
        QCOMPARE(log.rows[1].generation, 1);
        QCOMPARE(log.rows[1].best, -1.0);
        QCOMPARE(log.rows[1].mean, -std::numeric_limits<double>::infinity());
        QVERIFY(std::isnan(log.rows[1].worst));
        QCOMPARE(log.rows[1].elapsedSeconds, 1.25);

        log = readConvergenceLog(kLogStart + row(0, 32, 1, 1, 1, 0) + "1\t64\tlots\t1\t1\t1\n",
                                 "c.tsv");
        QCOMPARE(log.rows.size(), 1);
        QCOMPARE(log.error, QString("c.tsv:9: column best: expected a number, found \"lots\""));
        log = readConvergenceLog("# gaitsym optimise\ngen\tbest\n", "c.tsv");
        QVERIFY2(log.error.startsWith("c.tsv:2: expected the column header"),
                 qPrintable(log.error));
        log = readConvergenceLog(kLogStart + "0\t32\t1\t1\n", "c.tsv");
        QCOMPARE(log.error, QString("c.tsv:8: expected 6 tab-separated values, found 4"));
    }

    // A folder without a log is refused with a message, and nothing can be loaded from it.
    void aFolderWithoutALogIsRefused()
    {
        MainWindow &w = *m_window;
        QTemporaryDir empty;
        QVERIFY(openFolderThroughMenu(w, empty.path()));
        QVERIFY(dock()->isVisible());
        QVERIFY2(dock()->summaryLabel()->text().contains("Not an optimisation output folder"),
                 qPrintable(dock()->summaryLabel()->text()));
        QVERIFY(dock()->summaryLabel()->text().contains("convergence.tsv"));
        QVERIFY(!findAction(w, "Load Best Model of Selected Generation")->isEnabled());
        QVERIFY(!findAction(w, "Load Overall Best Model")->isEnabled());
    }

    // The plot has the log's values, follows the log as rows are appended, and a generation's
    // best model is one action away from running.
    void theConvergenceIsPlottedAndAGenerationsBestModelRuns()
    {
        MainWindow &w = *m_window;
        const QString folder = m_dir.filePath("run");
        QVERIFY(QDir().mkpath(folder));
        for (int g = 0; g < 4; ++g)
            QVERIFY(QFile::copy(kTwoBody, generationModelFile(folder, g)));
        const QString logFile = folder + "/convergence.tsv";
        QVERIFY(writeFile(logFile, kLogStart + row(0, 32, -2.5, -4, -9.5, 1.5) +
                                       row(1, 64, -1.25, -3, -8, 3)));

        QVERIFY(openFolderThroughMenu(w, folder));
        OptimisationDock *d = dock();
        QVERIFY(d->isVisible());
        QCOMPARE(ys(d->bestSeries()), (QList<double>{-2.5, -1.25}));
        QCOMPARE(ys(d->meanSeries()), (QList<double>{-4, -3}));
        QCOMPARE(ys(d->worstSeries()), (QList<double>{-9.5, -8}));
        QCOMPARE(d->generationList()->count(), 2);
        QCOMPARE(d->selectedGeneration(), 1); // the latest
        QVERIFY2(d->summaryLabel()->text().contains("Algorithm cmaes, seed 7"),
                 qPrintable(d->summaryLabel()->text()));
        QVERIFY(d->summaryLabel()->text().contains("Generation 1, 64 evaluations"));

        // The run goes on: two more generations, then part of a third still being written.
        // Generation 2 had a failed evaluation, which scores the lowest finite double: its
        // mean and worst are left out of the plot, which keeps its scale.
        QVERIFY(appendTo(logFile, row(2, 96, -0.75, -5.6e306, -1.7976931348623157e308, 4.5)));
        QVERIFY(QTest::qWaitFor([&] { return d->bestSeries()->count() == 3; }, 5000));
        QCOMPARE(d->worstSeries()->count(), 2);
        QCOMPARE(d->meanSeries()->count(), 2);
        QCOMPARE(d->selectedGeneration(), 2); // the selection follows the latest
        QVERIFY(appendTo(logFile, row(3, 128, -0.5, -1, -2, 6) + "4\t160\t-0.2"));
        QVERIFY(QTest::qWaitFor([&] { return d->bestSeries()->count() == 4; }, 5000));
        QTest::qWait(1200);
        QCOMPARE(ys(d->bestSeries()), (QList<double>{-2.5, -1.25, -0.75, -0.5}));
        QCOMPARE(d->generationList()->count(), 4);

        // A folder dropped on the window is opened in the dock as well.
        {
            d->hide();
            QMimeData data;
            data.setUrls({QUrl::fromLocalFile(folder)});
            QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, &data, Qt::LeftButton, {});
            QApplication::sendEvent(&w, &enter);
            QVERIFY(enter.isAccepted());
            QDropEvent drop(QPointF(50, 50), Qt::CopyAction, &data, Qt::LeftButton, {});
            QApplication::sendEvent(&w, &drop);
            QVERIFY(QTest::qWaitFor([&] { return d->isVisible(); }, 5000));
            QCOMPARE(d->folder(), QFileInfo(folder).absoluteFilePath());
            QCOMPARE(d->bestSeries()->count(), 4);
        }

        // Generation 1's best model, picked in the list and loaded by the File menu's action.
        d->generationList()->setFocus();
        QListWidgetItem *one = d->generationList()->item(1);
        QTest::mouseClick(d->generationList()->viewport(), Qt::LeftButton, {},
                          d->generationList()->visualItemRect(one).center());
        QCOMPARE(d->selectedGeneration(), 1);
        QVERIFY(triggerAndWaitForLoad(w, "Load Best Model of Selected Generation"));
        QCOMPARE(w.document()->path(),
                 QFileInfo(generationModelFile(folder, 1)).absoluteFilePath());
        // One click runs it.
        QVERIFY(trigger(w, "Run"));
        QVERIFY(QTest::qWaitFor([&] { return w.lastStatus().time > 0.01; }, 20000));
        if (findAction(w, "Pause")) // the model may have reached its time limit already
            QVERIFY(trigger(w, "Pause"));

        // Unsaved edits are not lost: the question comes first, and Cancel keeps them.
        w.editor()->appendPlainText("<!-- an edit -->");
        QVERIFY(w.document()->isModified());
        QString question;
        auto asked = answerQuestion(QMessageBox::Cancel, &question);
        QVERIFY(trigger(w, "Load Overall Best Model"));
        QVERIFY(QTest::qWaitFor([&] { return *asked; }, 5000));
        QVERIFY2(question.contains("generation-0003.xml"), qPrintable(question));
        QCOMPARE(w.document()->path(),
                 QFileInfo(generationModelFile(folder, 1)).absoluteFilePath());
        QVERIFY(w.editor()->toPlainText().contains("an edit"));

        // Discarded, the overall best (the latest generation's) loads.
        answerQuestion(QMessageBox::Discard);
        QVERIFY(triggerAndWaitForLoad(w, "Load Overall Best Model"));
        QCOMPARE(w.document()->path(),
                 QFileInfo(generationModelFile(folder, 3)).absoluteFilePath());

        // A resumed run rewrites the log (by rename) without the rows after its checkpoint.
        const QString rewritten = folder + "/convergence.tsv.new";
        QVERIFY(writeFile(rewritten, kLogStart + row(0, 32, -2.5, -4, -9.5, 1.5)));
        QFile::remove(logFile);
        QVERIFY(QFile::rename(rewritten, logFile));
        QVERIFY(QTest::qWaitFor([&] { return d->bestSeries()->count() == 1; }, 5000));
        QCOMPARE(d->generationList()->count(), 1);

        // A generation whose model is missing says so and loads nothing.
        QVERIFY(QFile::remove(generationModelFile(folder, 0)));
        const int loads = loadsEnded(w);
        QVERIFY(trigger(w, "Load Overall Best Model"));
        QTest::qWait(300);
        QCOMPARE(loadsEnded(w), loads);
        QVERIFY2(w.statusBar()->currentMessage().contains("generation-0000.xml is missing"),
                 qPrintable(w.statusBar()->currentMessage()));
    }

    // A real run of gaitsym optimise, opened while it is there to be read: the plot has every
    // generation's row, and the overall best model loads and scores, run in the window, what
    // the log says, bit for bit.
    void aRealOptimisationIsShownAndItsBestRuns()
    {
        MainWindow &w = *m_window;
        if (w.document()->isModified())
            answerQuestion(QMessageBox::Discard);
        QTemporaryDir dir;
        QVERIFY(writeFile(dir.filePath("ball.xml"), gaitsym::test::ballTemplate()));
        QVERIFY(writeFile(dir.filePath("start.txt"), gaitsym::test::kBallStartGenome));
        QProcess p;
        p.setWorkingDirectory(dir.path());
        p.start(GAITSYM_BINARY, {"optimise", "-c", "ball.xml", "--genome", "start.txt",
                                 "--algorithm", "de", "--population-size", "8", "--generations",
                                 "3", "--jobs", "1", "--output-dir", "run"});
        QVERIFY(p.waitForFinished(120000));
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());

        QVERIFY(openFolderThroughMenu(w, dir.filePath("run")));
        OptimisationDock *d = dock();
        const ConvergenceLog &log = d->log();
        QVERIFY2(log.error.isEmpty(), qPrintable(log.error));
        QCOMPARE(log.algorithm, QString("de"));
        QCOMPARE(log.rows.size(), 4); // generations 0 to 3
        QCOMPARE(log.rows.last().evaluations, 32);
        QCOMPARE(d->bestSeries()->count(), 4);
        QCOMPARE(d->bestSeries()->points().last().y(), log.rows.last().best);
        QVERIFY(log.rows.last().best >= log.rows.first().best);

        QVERIFY(triggerAndWaitForLoad(w, "Load Overall Best Model"));
        QCOMPARE(w.document()->path(),
                 QFileInfo(generationModelFile(dir.filePath("run"), 3)).absoluteFilePath());
        QVERIFY(trigger(w, "Run"));
        QVERIFY(QTest::qWaitFor([&] { return w.lastStatus().ended; }, 30000));
        QCOMPARE(w.lastStatus().steps, 501);
        QCOMPARE(w.lastStatus().fitness, log.rows.last().best);
    }
};

int runOptimisationTests(int argc, char **argv)
{
    TestOptimisation test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_optimisation.moc"
