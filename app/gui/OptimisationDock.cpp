// SPDX-License-Identifier: GPL-3.0-or-later
// OptimisationDock: the convergence log read and plotted with Qt Charts, the folder polled for a
// growing log (a rewrite by rename, as a resumed run does, is seen too), and a generation's best
// model handed to the window to open.
#include "OptimisationDock.h"

#include <QAction>
#include <QChart>
#include <QChartView>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QLegendMarker>
#include <QLineSeries>
#include <QListWidget>
#include <QMenu>
#include <QPushButton>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>

namespace gaitsym::gui {

namespace {

const QString kLogName = "convergence.tsv";

QString located(const QString &fileName, int line, const QString &column, const QString &what)
{
    QString where = fileName + ":" + QString::number(line) + ":";
    if (!column.isEmpty())
        where += " column " + column + ":";
    return where + " " + what;
}

QString shown(const QByteArray &text)
{
    const QString s = QString::fromUtf8(text);
    return s.size() > 40 ? s.left(40) + "…" : s;
}

} // namespace

ConvergenceLog readConvergenceLog(const QByteArray &text, const QString &fileName)
{
    ConvergenceLog log;
    const QStringList columns = kConvergenceHeader.split('\t');
    bool headerSeen = false;
    int lineNumber = 0;
    qsizetype start = 0;
    while (start < text.size()) {
        const qsizetype end = text.indexOf('\n', start);
        if (end < 0)
            break; // a row still being written
        ++lineNumber;
        QByteArray line = text.mid(start, end - start);
        start = end + 1;
        if (line.endsWith('\r'))
            line.chop(1);
        if (line.startsWith('#')) {
            const QString comment = QString::fromUtf8(line.mid(1)).trimmed();
            const qsizetype colon = comment.indexOf(':');
            if (colon > 0) {
                const QString key = comment.left(colon).trimmed();
                const QString value = comment.mid(colon + 1).trimmed();
                if (key == "algorithm")
                    log.algorithm = value;
                else if (key == "template")
                    log.templatePath = value;
                else if (key == "genome")
                    log.genomePath = value;
                else if (key == "seed")
                    log.seed = value;
            }
            continue;
        }
        if (line.trimmed().isEmpty())
            continue;
        if (!headerSeen) {
            if (QString::fromUtf8(line) != kConvergenceHeader) {
                log.error = located(fileName, lineNumber, QString(),
                                    "expected the column header \"" +
                                        QString(kConvergenceHeader).replace('\t', ' ') +
                                        "\" (tab-separated), found \"" + shown(line) + "\"");
                return log;
            }
            headerSeen = true;
            continue;
        }
        const QList<QByteArray> fields = line.split('\t');
        if (fields.size() != columns.size()) {
            log.error = located(fileName, lineNumber, QString(),
                                QString("expected %1 tab-separated values, found %2")
                                    .arg(columns.size())
                                    .arg(fields.size()));
            return log;
        }
        ConvergenceRow row;
        bool good = true;
        for (qsizetype c = 0; c < fields.size() && good; ++c) {
            bool ok = false;
            if (c == 0) {
                row.generation = fields[c].toInt(&ok);
                ok = ok && row.generation >= 0;
            } else if (c == 1) {
                row.evaluations = fields[c].toLongLong(&ok);
                ok = ok && row.evaluations >= 0;
            } else {
                // A failed evaluation's score may be nan or -inf in mean and worst.
                double *to[] = {&row.best, &row.mean, &row.worst, &row.elapsedSeconds};
                *to[c - 2] = fields[c].toDouble(&ok);
            }
            if (!ok) {
                log.error =
                    located(fileName, lineNumber, columns[c],
                            c < 2 ? "expected a whole number of at least 0, found \"" +
                                        shown(fields[c]) + "\""
                                  : "expected a number, found \"" + shown(fields[c]) + "\"");
                good = false;
            }
        }
        if (!good)
            return log;
        log.rows.append(row);
    }
    return log;
}

QString generationGenomeFile(const QString &folder, int generation)
{
    return QDir(folder).filePath(QString("generation-%1.txt").arg(generation, 4, 10, QChar('0')));
}

QString generationModelFile(const QString &folder, int generation)
{
    return QDir(folder).filePath(QString("generation-%1.xml").arg(generation, 4, 10, QChar('0')));
}

OptimisationDock::OptimisationDock(QWidget *parent) : QDockWidget("Optimisation", parent)
{
    setObjectName("OptimisationDock");
    auto *panel = new QWidget(this);
    auto *v = new QVBoxLayout(panel);
    v->setContentsMargins(2, 2, 2, 2);
    m_summary =
        new QLabel("No optimisation folder is open (File ▸ Open Optimisation Folder…).", panel);
    m_summary->setWordWrap(true);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);

    m_chart = new QChart();
    auto series = [this](const QString &name, double width) {
        auto *s = new QLineSeries();
        s->setName(name);
        QPen pen = s->pen();
        pen.setWidthF(width);
        s->setPen(pen);
        m_chart->addSeries(s);
        return s;
    };
    m_best = series("best so far", 2.5);
    m_mean = series("mean", 1.2);
    m_worst = series("worst", 1.0);
    m_generationAxis = new QValueAxis();
    m_generationAxis->setTitleText("generation");
    m_generationAxis->setLabelFormat("%.0f");
    m_scoreAxis = new QValueAxis();
    m_scoreAxis->setTitleText("score (higher is better)");
    m_scoreAxis->setLabelFormat("%.4g");
    m_chart->addAxis(m_generationAxis, Qt::AlignBottom);
    m_chart->addAxis(m_scoreAxis, Qt::AlignLeft);
    for (QLineSeries *s : {m_best, m_mean, m_worst}) {
        s->attachAxis(m_generationAxis);
        s->attachAxis(m_scoreAxis);
    }
    m_chart->legend()->setAlignment(Qt::AlignBottom);
    m_chart->setMargins(QMargins(4, 4, 4, 4));
    m_view = new QChartView(m_chart, panel);
    m_view->setRenderHint(QPainter::Antialiasing);
    m_view->setMinimumSize(320, 200);

    m_list = new QListWidget(panel);
    m_list->setObjectName("OptimisationGenerations");
    m_list->setSelectionMode(QAbstractItemView::SingleSelection);
    m_list->setMaximumHeight(140);

    auto *load = new QPushButton("Load Best Model of Selected Generation", panel);
    load->setObjectName("OptimisationLoad");

    v->addWidget(m_summary);
    v->addWidget(m_view, 1);
    v->addWidget(m_list);
    v->addWidget(load);
    setWidget(panel);

    m_loadSelected = new QAction("Load Best Model of Selected &Generation", this);
    m_loadSelected->setShortcut(QKeySequence("Ctrl+Shift+G"));
    m_loadSelected->setStatusTip("Opens the selected generation's best model, ready to run");
    m_loadBest = new QAction("Load Overall &Best Model", this);
    m_loadBest->setStatusTip("Opens the best model the optimisation has found so far");
    connect(m_loadSelected, &QAction::triggered, this,
            [this] { loadGeneration(selectedGeneration()); });
    connect(m_loadBest, &QAction::triggered, this, [this] {
        if (!m_log.rows.isEmpty())
            loadGeneration(m_log.rows.last().generation);
    });
    connect(load, &QPushButton::clicked, m_loadSelected, &QAction::trigger);
    connect(m_list, &QListWidget::itemSelectionChanged, this, &OptimisationDock::updateActions);
    connect(m_list, &QListWidget::itemActivated, m_loadSelected, &QAction::trigger);
    connect(m_loadSelected, &QAction::changed, load,
            [this, load] { load->setEnabled(m_loadSelected->isEnabled()); });

    m_poll.setInterval(500);
    connect(&m_poll, &QTimer::timeout, this, &OptimisationDock::reread);
    updateActions();
}

void OptimisationDock::addActions(QMenu *menu,
                                  std::function<QString(const QString &start)> chooseFolder)
{
    QAction *open = menu->addAction("Open &Optimisation Folder…");
    open->setShortcut(QKeySequence("Ctrl+Shift+O"));
    open->setStatusTip("Shows a gaitsym optimise output folder: its convergence and its models");
    connect(open, &QAction::triggered, this, [this, chooseFolder] {
        const QString folder = chooseFolder(m_folder);
        if (!folder.isEmpty())
            openFolder(folder);
    });
    menu->addAction(m_loadSelected);
    menu->addAction(m_loadBest);
}

bool OptimisationDock::openFolder(const QString &folder)
{
    m_folder = QFileInfo(folder).absoluteFilePath();
    m_text.clear();
    m_size = -1;
    m_modified = QDateTime();
    m_log = ConvergenceLog();
    show();
    raise();
    const QString logFile = QDir(m_folder).filePath(kLogName);
    if (!QFileInfo(logFile).isFile()) {
        m_poll.stop();
        m_folder.clear();
        showLog();
        const QString text =
            "Not an optimisation output folder: " + QDir::toNativeSeparators(folder) + " has no " +
            kLogName + " (gaitsym optimise --output-dir writes one)";
        m_summary->setText(text);
        emit message(text);
        return false;
    }
    reread();
    m_poll.start();
    if (!m_log.rows.isEmpty())
        selectGeneration(m_log.rows.last().generation);
    emit message("Optimisation folder " + QDir::toNativeSeparators(m_folder) + ": " +
                 QString::number(m_log.rows.size()) + " generation(s)");
    return m_log.error.isEmpty();
}

void OptimisationDock::reread()
{
    if (m_folder.isEmpty())
        return;
    QFileInfo info(QDir(m_folder).filePath(kLogName));
    info.refresh();
    if (info.exists() && info.size() == m_size && info.lastModified() == m_modified)
        return;
    m_size = info.size();
    m_modified = info.lastModified();
    QFile file(info.absoluteFilePath());
    if (!file.open(QIODevice::ReadOnly))
        return; // between a rewrite's rename and the next poll; read next time
    const QByteArray text = file.readAll();
    if (text == m_text)
        return;
    m_text = text;
    m_log = readConvergenceLog(text, QDir::toNativeSeparators(info.absoluteFilePath()));
    showLog();
}

void OptimisationDock::showLog()
{
    const int selected = selectedGeneration();
    const bool followLast =
        selected < 0 || (m_list->count() > 0 &&
                         selected == m_list->item(m_list->count() - 1)->data(Qt::UserRole).toInt());
    QList<QPointF> best, mean, worst;
    double low = std::numeric_limits<double>::infinity(), high = -low;
    // A failed evaluation scores the lowest finite double (docs/optimise.md), which would
    // squash every other value into a line: such means and worsts are left out of the plot.
    auto plotted = [](double v) { return std::isfinite(v) && std::abs(v) < 1e300; };
    auto extend = [&](double v) {
        if (plotted(v)) {
            low = std::min(low, v);
            high = std::max(high, v);
        }
    };
    m_list->clear();
    for (const ConvergenceRow &row : m_log.rows) {
        if (plotted(row.best))
            best.append(QPointF(row.generation, row.best));
        if (plotted(row.mean))
            mean.append(QPointF(row.generation, row.mean));
        if (plotted(row.worst))
            worst.append(QPointF(row.generation, row.worst));
        extend(row.best);
        extend(row.mean);
        extend(row.worst);
        auto *item = new QListWidgetItem(QString("Generation %1: best %2 (%3 evaluations)")
                                             .arg(row.generation)
                                             .arg(row.best, 0, 'g', 10)
                                             .arg(row.evaluations),
                                         m_list);
        item->setData(Qt::UserRole, row.generation);
    }
    m_best->replace(best);
    m_mean->replace(mean);
    m_worst->replace(worst);
    const int last = m_log.rows.isEmpty() ? 0 : m_log.rows.last().generation;
    m_generationAxis->setRange(0, std::max(1, last));
    if (!(low <= high)) {
        low = 0;
        high = 1;
    } else if (high - low < 1e-12 * std::max(1.0, std::abs(high))) {
        low -= 0.5 * std::max(1e-9, std::abs(low) * 1e-3);
        high += 0.5 * std::max(1e-9, std::abs(high) * 1e-3);
    } else {
        const double margin = 0.05 * (high - low);
        low -= margin;
        high += margin;
    }
    m_scoreAxis->setRange(low, high);

    if (!m_log.rows.isEmpty())
        selectGeneration(followLast ? last : selected);

    QString summary;
    if (m_folder.isEmpty()) {
        summary = "No optimisation folder is open (File ▸ Open Optimisation Folder…).";
    } else {
        summary = QDir::toNativeSeparators(m_folder);
        if (!m_log.algorithm.isEmpty())
            summary += "\nAlgorithm " + m_log.algorithm +
                       (m_log.seed.isEmpty() ? QString() : ", seed " + m_log.seed);
        if (m_log.rows.isEmpty()) {
            summary += "\nNo generation has finished yet.";
        } else {
            const ConvergenceRow &row = m_log.rows.last();
            summary += QString("\nGeneration %1, %2 evaluations, %3 s: best score %4")
                           .arg(row.generation)
                           .arg(row.evaluations)
                           .arg(row.elapsedSeconds, 0, 'f', 1)
                           .arg(row.best, 0, 'g', 10);
        }
        if (!m_log.error.isEmpty())
            summary += "\n" + m_log.error;
    }
    m_summary->setText(summary);
    updateActions();
}

int OptimisationDock::selectedGeneration() const
{
    const QList<QListWidgetItem *> items = m_list->selectedItems();
    return items.size() == 1 ? items.first()->data(Qt::UserRole).toInt() : -1;
}

void OptimisationDock::selectGeneration(int generation)
{
    for (int i = 0; i < m_list->count(); ++i)
        if (m_list->item(i)->data(Qt::UserRole).toInt() == generation) {
            m_list->setCurrentRow(i);
            m_list->scrollToItem(m_list->item(i));
            return;
        }
}

void OptimisationDock::updateActions()
{
    m_loadSelected->setEnabled(selectedGeneration() >= 0);
    m_loadBest->setEnabled(!m_log.rows.isEmpty());
}

void OptimisationDock::loadGeneration(int generation)
{
    if (generation < 0 || m_folder.isEmpty())
        return;
    const QString model = generationModelFile(m_folder, generation);
    if (!QFileInfo(model).isFile()) {
        emit message("Generation " + QString::number(generation) +
                     " has no best model: " + QDir::toNativeSeparators(model) + " is missing");
        return;
    }
    emit openModel(model);
}

} // namespace gaitsym::gui
