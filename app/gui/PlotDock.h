// SPDX-License-Identifier: GPL-3.0-or-later
// PlotDock: the "Plot" dock: one quantity chosen from a list (fitness, time, energies, body
// positions, hinge angles, muscle tensions and activations) drawn against simulated time. The
// simulation thread samples it at a fixed simulated-time interval and sends the samples with
// its snapshots, so a curve's shape does not depend on how fast the machine draws.
#pragma once

#include "SimulationWorker.h"

#include <QDockWidget>

class QChart;
class QChartView;
class QComboBox;
class QLineSeries;
class QValueAxis;

namespace gaitsym::gui {

class PlotDock : public QDockWidget {
    Q_OBJECT
public:
    // At most this many points are kept: beyond it every other point is dropped (and from then
    // on every other sample), so the whole run stays in view.
    static constexpr qsizetype kMaxPoints = 20000;

    explicit PlotDock(QWidget *parent = nullptr);

    // A new or restarted model: its quantities. The choice is kept when the new model has a
    // quantity of the same name; the plot is cleared either way.
    void setQuantities(const QStringList &names);
    // One snapshot's samples of the chosen quantity.
    void addSamples(const RunStatus &status);
    void clear();
    // The chosen quantity's name (empty for none).
    QString chosenQuantity() const;

    // For tests.
    QComboBox *quantityBox() const { return m_quantity; }
    QLineSeries *series() const { return m_series; }
    QValueAxis *timeAxis() const { return m_timeAxis; }
    QValueAxis *valueAxis() const { return m_valueAxis; }
    QChartView *chartView() const { return m_view; }

signals:
    // The simulation thread is to sample this quantity; samples carry the generation.
    void quantityChosen(const QString &name, int generation);

private:
    void choose();
    void updateAxes();

    QComboBox *m_quantity = nullptr;
    QChart *m_chart = nullptr;
    QChartView *m_view = nullptr;
    QLineSeries *m_series = nullptr;
    QValueAxis *m_timeAxis = nullptr, *m_valueAxis = nullptr;
    QList<QPointF> m_points;
    qsizetype m_received = 0; // samples received since the plot was cleared
    qsizetype m_keepEvery = 1;
    int m_generation = 0;
    double m_minTime = 0, m_maxTime = 0, m_minValue = 0, m_maxValue = 0;
};

} // namespace gaitsym::gui
