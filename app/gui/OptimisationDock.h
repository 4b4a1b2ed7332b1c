// SPDX-License-Identifier: GPL-3.0-or-later
// OptimisationDock: an output folder of `gaitsym optimise` in the window (File ▸ Open
// Optimisation Folder…). The "Optimisation" dock plots the folder's convergence log (best so far,
// the generation's mean and worst, against the generation) and keeps it up to date while the run
// goes on; its list names every generation, and "Load Best Model of Selected Generation" opens
// that generation's best substituted model, ready to run.
#pragma once

#include <QDateTime>
#include <QDockWidget>
#include <QList>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <functional>

class QAction;
class QChart;
class QChartView;
class QLabel;
class QLineSeries;
class QListWidget;
class QMenu;
class QValueAxis;

namespace gaitsym::gui {

// One row of a convergence log.
struct ConvergenceRow {
    int generation = 0;
    long long evaluations = 0;
    double best = 0, mean = 0, worst = 0; // scores: higher is better
    double elapsedSeconds = 0;
};

// A convergence log (`convergence.tsv`) as read. The header's comment lines give the run's
// settings; the rows are in the file's order.
struct ConvergenceLog {
    QString algorithm, templatePath, genomePath, seed;
    QList<ConvergenceRow> rows;
    // "FILE:LINE: column NAME: what was expected, and what was found"; the rows before the first
    // bad one are kept. Empty when the file is good.
    QString error;
};

// The column header line the log has, exactly (tab-separated).
inline const QString kConvergenceHeader = "generation\tevaluations\tbest\tmean\tworst\telapsed_s";

// Reads a log's text. `fileName` is for the messages. A last line without its newline is a row
// still being written and is left for the next read.
ConvergenceLog readConvergenceLog(const QByteArray &text, const QString &fileName);

// The files of one generation in an output folder: its best genome and its best model.
QString generationGenomeFile(const QString &folder, int generation);
QString generationModelFile(const QString &folder, int generation);

class OptimisationDock : public QDockWidget {
    Q_OBJECT
public:
    explicit OptimisationDock(QWidget *parent = nullptr);

    // File ▸ Open Optimisation Folder…, Load Best Model of Selected Generation and Load Overall
    // Best Model. `chooseFolder` asks for the folder (the window's prompt); an empty answer does
    // nothing.
    void addActions(QMenu *menu, std::function<QString(const QString &start)> chooseFolder);

    // Shows the folder's log in the dock and follows it. False (and a message in the dock and
    // through message()) when the folder has no readable convergence log.
    bool openFolder(const QString &folder);
    const QString &folder() const { return m_folder; }
    const ConvergenceLog &log() const { return m_log; }
    // The generation selected in the list (-1: none).
    int selectedGeneration() const;
    void selectGeneration(int generation);

    // For tests.
    QLineSeries *bestSeries() const { return m_best; }
    QLineSeries *meanSeries() const { return m_mean; }
    QLineSeries *worstSeries() const { return m_worst; }
    QListWidget *generationList() const { return m_list; }
    QLabel *summaryLabel() const { return m_summary; }

signals:
    // A model file to open in the window (it asks first about unsaved changes).
    void openModel(const QString &path);
    void message(const QString &text);

private:
    void reread();
    void showLog();
    void updateActions();
    void loadGeneration(int generation);

    QString m_folder;
    ConvergenceLog m_log;
    QByteArray m_text; // the log's bytes as last read
    QDateTime m_modified;
    qint64 m_size = -1;
    QTimer m_poll;
    QLabel *m_summary = nullptr;
    QChart *m_chart = nullptr;
    QChartView *m_view = nullptr;
    QLineSeries *m_best = nullptr, *m_mean = nullptr, *m_worst = nullptr;
    QValueAxis *m_generationAxis = nullptr, *m_scoreAxis = nullptr;
    QListWidget *m_list = nullptr;
    QAction *m_loadSelected = nullptr, *m_loadBest = nullptr;
};

} // namespace gaitsym::gui
