// PlotDock: the "Plot" dock: one quantity chosen from a list (fitness, time, energies, body
// positions, hinge angles, muscle tensions and activations) drawn against simulation time, a
// point per snapshot the simulation thread sends, the axes growing with the data.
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
    explicit PlotDock(QWidget *parent = nullptr);

    // A new or restarted model: its quantities. The choice is kept when the new model has a
    // quantity of the same name; the plot is cleared either way.
    void setQuantities(const QStringList &names);
    // One snapshot's values: a point for the chosen quantity.
    void addSample(const RunStatus &status);
    void clear();

    // For tests.
    QComboBox *quantityBox() const { return m_quantity; }
    QLineSeries *series() const { return m_series; }
    QValueAxis *timeAxis() const { return m_timeAxis; }
    QValueAxis *valueAxis() const { return m_valueAxis; }

private:
    QComboBox *m_quantity = nullptr;
    QChart *m_chart = nullptr;
    QChartView *m_view = nullptr;
    QLineSeries *m_series = nullptr;
    QValueAxis *m_timeAxis = nullptr, *m_valueAxis = nullptr;
    double m_minTime = 0, m_maxTime = 0, m_minValue = 0, m_maxValue = 0;
};

} // namespace gaitsym::gui
