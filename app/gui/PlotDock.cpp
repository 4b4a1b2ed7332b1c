// PlotDock: a Qt Charts line series of the chosen quantity against time.
#include "PlotDock.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QLineSeries>
#include <QVBoxLayout>
#include <QValueAxis>

#include <cmath>

namespace gaitsym::gui {

PlotDock::PlotDock(QWidget *parent) : QDockWidget("Plot", parent)
{
    setObjectName("PlotDock");
    auto *panel = new QWidget(this);
    auto *v = new QVBoxLayout(panel);
    v->setContentsMargins(2, 2, 2, 2);
    m_quantity = new QComboBox(panel);
    m_quantity->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    m_quantity->addItem("(none)");

    m_series = new QLineSeries();
    m_chart = new QChart();
    m_chart->legend()->hide();
    m_chart->addSeries(m_series);
    m_timeAxis = new QValueAxis();
    m_timeAxis->setTitleText("time (s)");
    m_valueAxis = new QValueAxis();
    m_chart->addAxis(m_timeAxis, Qt::AlignBottom);
    m_chart->addAxis(m_valueAxis, Qt::AlignLeft);
    m_series->attachAxis(m_timeAxis);
    m_series->attachAxis(m_valueAxis);
    m_view = new QChartView(m_chart, panel);
    m_view->setRenderHint(QPainter::Antialiasing);
    m_view->setMinimumSize(240, 160);

    v->addWidget(m_quantity);
    v->addWidget(m_view, 1);
    setWidget(panel);
    connect(m_quantity, &QComboBox::currentIndexChanged, this, &PlotDock::clear);
    clear();
}

void PlotDock::setQuantities(const QStringList &names)
{
    const QString chosen = m_quantity->currentText();
    {
        const QSignalBlocker block(m_quantity);
        m_quantity->clear();
        m_quantity->addItem("(none)");
        m_quantity->addItems(names);
        const int index = m_quantity->findText(chosen);
        m_quantity->setCurrentIndex(std::max(0, index));
    }
    clear();
}

void PlotDock::clear()
{
    m_series->clear();
    m_chart->setTitle(m_quantity->currentIndex() > 0 ? m_quantity->currentText() : QString());
    m_timeAxis->setRange(0, 1);
    m_valueAxis->setRange(0, 1);
}

void PlotDock::addSample(const RunStatus &status)
{
    // Item 0 is "(none)"; item i is the snapshot's quantity i − 1.
    const int index = m_quantity->currentIndex() - 1;
    if (index < 0 || index >= status.quantities.size())
        return;
    const double value = status.quantities[index];
    if (!std::isfinite(value) || !std::isfinite(status.time))
        return;
    if (m_series->count() == 0) {
        m_minTime = m_maxTime = status.time;
        m_minValue = m_maxValue = value;
    }
    m_series->append(status.time, value);
    m_minTime = std::min(m_minTime, status.time);
    m_maxTime = std::max(m_maxTime, status.time);
    m_minValue = std::min(m_minValue, value);
    m_maxValue = std::max(m_maxValue, value);
    // The axes take in every point, with a margin on the value axis; a flat line or a single
    // point gets a range of its own size (or 1 about zero).
    const double timeSpan = m_maxTime - m_minTime;
    m_timeAxis->setRange(m_minTime, timeSpan > 0 ? m_maxTime : m_minTime + 1e-3);
    double span = m_maxValue - m_minValue;
    if (!(span > 0))
        span = std::max(std::abs(m_maxValue), 1.0) * 1e-3;
    m_valueAxis->setRange(m_minValue - 0.05 * span, m_maxValue + 0.05 * span);
}

} // namespace gaitsym::gui
