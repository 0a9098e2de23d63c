#include "ui/SessionReport.h"

#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_renderer.h>
#include <qwt_text.h>

#include <QApplication>
#include <QCoreApplication>
#include <QFontMetricsF>
#include <QJsonArray>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QThread>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ui/records/RecordStore.h"

namespace softcpm {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("SessionReport", text); }

QString number(double v, int decimals) {
    return std::isfinite(v) ? QLocale::c().toString(v, 'f', decimals) : QStringLiteral("-");
}

QString jsonValueText(const QJsonValue& v) {
    switch (v.type()) {
        case QJsonValue::Bool:
            return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
        case QJsonValue::Double: {
            const double d = v.toDouble();
            return d == std::floor(d) && std::abs(d) < 1e15 ? QString::number(d, 'f', 0)
                                                            : QString::number(d, 'g', 6);
        }
        case QJsonValue::String:
            return v.toString();
        case QJsonValue::Null:
        case QJsonValue::Undefined:
            return QStringLiteral("-");
        default:
            return QStringLiteral("...");
    }
}

QString localTime(const QDateTime& t) {
    return t.isValid() ? t.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss 'UTC'"))
                       : QStringLiteral("-");
}

/// Lays the report out top to bottom on A4 pages, starting a new page when a block does not
/// fit. Coordinates are device pixels of the PDF writer.
class ReportLayout {
public:
    ReportLayout(QPdfWriter& writer, QPainter& painter) : m_writer(writer), m_painter(painter) {
        m_page = QRectF(QPointF(0, 0), QSizeF(painter.viewport().size()));
        m_y = 0;
        m_base = QFont(QStringLiteral("DejaVu Sans"));
        m_base.setPointSizeF(9.5);
    }

    double width() const { return m_page.width(); }
    double lineHeight(double scale = 1.0) const {
        QFont f = m_base;
        f.setPointSizeF(m_base.pointSizeF() * scale);
        return QFontMetricsF(f, &m_writer).lineSpacing();
    }

    void ensure(double height) {
        if (m_y + height > m_page.height() && m_y > 0) {
            newPage();
        }
    }
    void newPage() {
        m_writer.newPage();
        m_y = 0;
    }

    void title(const QString& text, const QString& subtitle) {
        QFont f = m_base;
        f.setPointSizeF(17);
        f.setBold(true);
        m_painter.setFont(f);
        const double h = QFontMetricsF(f, &m_writer).lineSpacing();
        m_painter.setPen(QColor(20, 40, 90));
        m_painter.drawText(QRectF(0, m_y, width(), h), Qt::AlignLeft | Qt::AlignVCenter, text);
        m_y += h;
        QFont s = m_base;
        s.setPointSizeF(10);
        m_painter.setFont(s);
        m_painter.setPen(Qt::black);
        const double sh = QFontMetricsF(s, &m_writer).lineSpacing();
        m_painter.drawText(QRectF(0, m_y, width(), sh), Qt::AlignLeft | Qt::AlignVCenter, subtitle);
        m_y += sh * 1.4;
    }

    void heading(const QString& text) {
        QFont f = m_base;
        f.setPointSizeF(12);
        f.setBold(true);
        const double h = QFontMetricsF(f, &m_writer).lineSpacing();
        ensure(h * 3);
        m_y += h * 0.4;
        m_painter.setFont(f);
        m_painter.setPen(QColor(20, 40, 90));
        m_painter.drawText(QRectF(0, m_y, width(), h), Qt::AlignLeft | Qt::AlignVCenter, text);
        m_y += h;
        m_painter.setPen(QPen(QColor(20, 40, 90), 2));
        m_painter.drawLine(QPointF(0, m_y), QPointF(width(), m_y));
        m_y += h * 0.25;
        m_painter.setPen(Qt::black);
    }

    void paragraph(const QString& text) {
        m_painter.setFont(m_base);
        const QFontMetricsF fm(m_base, &m_writer);
        const QRectF bounds =
            fm.boundingRect(QRectF(0, 0, width(), 1e6), Qt::TextWordWrap | Qt::AlignLeft, text);
        ensure(bounds.height());
        m_painter.drawText(QRectF(0, m_y, width(), bounds.height() + 2),
                           Qt::TextWordWrap | Qt::AlignLeft, text);
        m_y += bounds.height() + fm.lineSpacing() * 0.3;
    }

    /// Label/value pairs in @p columns columns.
    void grid(const std::vector<std::pair<QString, QString>>& pairs, int columns,
              double labelFraction = 0.6) {
        if (pairs.empty()) {
            paragraph(tr("(none)"));
            return;
        }
        const QFontMetricsF fm(m_base, &m_writer);
        const double lh = fm.lineSpacing() * 1.1;
        const double columnWidth = width() / columns;
        const int rows = static_cast<int>((pairs.size() + columns - 1) / columns);
        QFont bold = m_base;
        bold.setBold(true);
        for (int r = 0; r < rows; ++r) {
            ensure(lh);
            for (int c = 0; c < columns; ++c) {
                const std::size_t i = static_cast<std::size_t>(c * rows + r);  // down, then across
                if (i >= pairs.size()) {
                    continue;
                }
                const double x = c * columnWidth;
                m_painter.setFont(m_base);
                m_painter.setPen(QColor(80, 80, 80));
                const double gap = fm.averageCharWidth();
                const double labelWidth = columnWidth * labelFraction - gap;
                const double valueWidth = columnWidth * (1.0 - labelFraction) - gap;
                m_painter.drawText(QRectF(x, m_y, labelWidth, lh), Qt::AlignLeft | Qt::AlignVCenter,
                                   fm.elidedText(pairs[i].first, Qt::ElideRight, labelWidth));
                m_painter.setFont(bold);
                m_painter.setPen(Qt::black);
                m_painter.drawText(QRectF(x + columnWidth * labelFraction, m_y, valueWidth, lh),
                                   Qt::AlignLeft | Qt::AlignVCenter,
                                   QFontMetricsF(bold, &m_writer)
                                       .elidedText(pairs[i].second, Qt::ElideRight, valueWidth));
            }
            m_y += lh;
        }
        m_y += lh * 0.3;
    }

    /// A table with a header row; @p widths are fractions of the page width.
    void table(const QStringList& header, const std::vector<double>& widths,
               const std::vector<QStringList>& rows) {
        QFont small = m_base;
        small.setPointSizeF(8);
        QFont bold = small;
        bold.setBold(true);
        const QFontMetricsF fm(small, &m_writer);
        const double lh = fm.lineSpacing() * 1.15;
        auto drawRow = [&](const QStringList& cells, const QFont& font, bool shade) {
            if (shade) {
                m_painter.fillRect(QRectF(0, m_y, width(), lh), QColor(238, 241, 247));
            }
            m_painter.setFont(font);
            double x = 0;
            for (int c = 0; c < cells.size() && c < static_cast<int>(widths.size()); ++c) {
                const double w = widths[static_cast<std::size_t>(c)] * width();
                m_painter.drawText(
                    QRectF(x + 6, m_y, w - 12, lh), Qt::AlignLeft | Qt::AlignVCenter,
                    QFontMetricsF(font, &m_writer).elidedText(cells[c], Qt::ElideRight, w - 12));
                x += w;
            }
            m_y += lh;
        };
        ensure(lh * 3);
        drawRow(header, bold, true);
        for (std::size_t r = 0; r < rows.size(); ++r) {
            if (m_y + lh > m_page.height()) {
                newPage();
                drawRow(header, bold, true);
            }
            drawRow(rows[r], small, r % 2 == 1);
        }
        m_y += lh * 0.5;
    }

    /// The plot rendered by QwtPlotRenderer into the next @p height pixels.
    void plot(QwtPlot& plot, double height) {
        ensure(height);
        QwtPlotRenderer renderer;
        renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, false);
        renderer.setDiscardFlag(QwtPlotRenderer::DiscardCanvasFrame, true);
        renderer.render(&plot, &m_painter, QRectF(0, m_y, width(), height));
        m_y += height + lineHeight() * 0.5;
    }

    double remaining() const { return m_page.height() - m_y; }
    double pageHeight() const { return m_page.height(); }

private:
    QPdfWriter& m_writer;
    QPainter& m_painter;
    QRectF m_page;
    double m_y = 0;
    QFont m_base;
};

struct CurveSpec {
    QString title;
    const ReportSeries* series;
    QColor color;
    bool dashed;
};

/// One QwtPlot with its curves; the plot owns and deletes the items.
void buildPlot(QwtPlot& plot, const QString& title, const QString& yLabel,
               const std::vector<CurveSpec>& curves) {
    plot.setAutoFillBackground(true);
    QPalette palette = plot.palette();
    palette.setColor(QPalette::Window, Qt::white);
    plot.setPalette(palette);
    plot.setCanvasBackground(Qt::white);
    QwtText t(title);
    QFont tf = t.font();
    tf.setPointSizeF(10);
    tf.setBold(true);
    t.setFont(tf);
    plot.setTitle(t);
    QwtText xt(tr("time (s)"));
    QwtText yt(yLabel);
    QFont af = xt.font();
    af.setPointSizeF(8.5);
    xt.setFont(af);
    yt.setFont(af);
    plot.setAxisTitle(QwtAxis::XBottom, xt);
    plot.setAxisTitle(QwtAxis::YLeft, yt);
    QFont scaleFont = plot.axisFont(QwtAxis::XBottom);
    scaleFont.setPointSizeF(8);
    plot.setAxisFont(QwtAxis::XBottom, scaleFont);
    plot.setAxisFont(QwtAxis::YLeft, scaleFont);
    auto* legend = new QwtLegend();
    QFont lf = legend->font();
    lf.setPointSizeF(8);
    legend->setFont(lf);
    plot.insertLegend(legend, QwtPlot::BottomLegend);
    auto* grid = new QwtPlotGrid();
    grid->setMajorPen(QColor(215, 215, 215), 0.0, Qt::DotLine);
    grid->attach(&plot);
    double xMin = std::numeric_limits<double>::infinity();
    double xMax = -xMin;
    for (const CurveSpec& c : curves) {
        if (!c.series->timeS.empty()) {
            xMin = std::min(xMin, c.series->timeS.front());
            xMax = std::max(xMax, c.series->timeS.back());
        }
        auto* curve = new QwtPlotCurve(c.title);
        QPen pen(c.color, 0.0);  // cosmetic: one device pixel wide at any scale
        pen.setWidthF(1.2);
        pen.setCosmetic(true);
        if (c.dashed) {
            pen.setStyle(Qt::DashLine);
        }
        curve->setPen(pen);
        curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
        curve->setSamples(c.series->timeS.data(), c.series->value.data(),
                          static_cast<int>(c.series->timeS.size()));
        curve->attach(&plot);
    }
    if (xMax > xMin) {
        plot.setAxisScale(QwtAxis::XBottom, xMin, xMax);
    }
    plot.resize(900, 320);
    plot.replot();
}

std::vector<std::pair<QString, QString>> pairsOf(const QJsonObject& o) {
    std::vector<std::pair<QString, QString>> pairs;
    for (auto it = o.begin(); it != o.end(); ++it) {
        pairs.emplace_back(it.key(), jsonValueText(it.value()));
    }
    return pairs;
}

}  // namespace

// --- decimation -----------------------------------------------------------------------------

void MinMaxDecimator::add(double timeS, double value) {
    if (!std::isfinite(value)) {
        return;  // a sensor fault's NaN is in the events, not on the plot
    }
    if (m_inBucket == 0) {
        m_minT = m_maxT = timeS;
        m_minV = m_maxV = value;
    } else {
        if (value < m_minV) {
            m_minV = value;
            m_minT = timeS;
        }
        if (value > m_maxV) {
            m_maxV = value;
            m_maxT = timeS;
        }
    }
    if (++m_inBucket >= m_bucketSize) {
        flush();
    }
}

void MinMaxDecimator::flush() {
    if (m_inBucket == 0) {
        return;
    }
    if (m_minT == m_maxT) {
        m_series.timeS.push_back(m_minT);
        m_series.value.push_back(m_minV);
    } else {
        const bool minFirst = m_minT < m_maxT;
        m_series.timeS.push_back(minFirst ? m_minT : m_maxT);
        m_series.value.push_back(minFirst ? m_minV : m_maxV);
        m_series.timeS.push_back(minFirst ? m_maxT : m_minT);
        m_series.value.push_back(minFirst ? m_maxV : m_minV);
    }
    m_inBucket = 0;
}

ReportSeries MinMaxDecimator::finish() {
    flush();
    return std::move(m_series);
}

// --- data -----------------------------------------------------------------------------------

SessionReportData loadSessionReportData(Database& db, qint64 sessionId) {
    RecordStore store(db);
    SessionReportData data;
    const std::optional<SessionRecord> session = store.session(sessionId);
    if (!session) {
        throw RecordsError(QCoreApplication::translate("SessionReport", "session %1 does not exist")
                               .arg(sessionId));
    }
    data.session = *session;
    if (const std::optional<User> user = store.user(session->userId)) {
        data.userLogin = user->login;
        data.userName = user->fullName;
    }
    if (session->patientId != 0) {
        data.patient = store.patient(session->patientId);
        data.prescription = prescriptionAtSessionStart(db, *session);
    }
    data.events = loadEvents(db, sessionId);
    const std::uint64_t expected =
        static_cast<std::uint64_t>(std::max<qint64>(session->sampleCount, 1));
    const std::uint64_t bucket = std::max<std::uint64_t>(
        1, (expected + kReportMaxPointsPerCurve / 2 - 1) / (kReportMaxPointsPerCurve / 2));
    MinMaxDecimator reference(bucket), angle(bucket), error(bucket), pa(bucket), pb(bucket);
    // The report's curves by channel (SampleSchema.h), not by field.
    const std::pair<MinMaxDecimator*, SampleChannelId> curves[] = {
        {&reference, SampleChannelId::Reference},
        {&angle, SampleChannelId::Angle},
        {&error, SampleChannelId::Error},
        {&pa, SampleChannelId::PressureA},
        {&pb, SampleChannelId::PressureB}};
    forEachSample(db, sessionId, [&](const RecordedSample& s) {
        for (const auto& [decimator, id] : curves)
            decimator->add(s.timeS, sampleChannel(id).get(s));
        ++data.samples;
    });
    data.reference = reference.finish();
    data.angle = angle.finish();
    data.error = error.finish();
    data.pressureA = pa.finish();
    data.pressureB = pb.finish();
    return data;
}

// --- rendering ------------------------------------------------------------------------------

bool renderSessionReportPdf(const SessionReportData& data, const QString& path, QString* error) {
    auto fail = [&](const QString& message) {
        if (error != nullptr) {
            *error = message;
        }
        return false;
    };
    if (qobject_cast<QApplication*>(QCoreApplication::instance()) == nullptr) {
        return fail(tr("the PDF report needs a QApplication (Qwt plots are widgets)"));
    }
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        return fail(tr("%1: cannot be written: %2").arg(path, file.errorString()));
    }
    const SessionRecord& s = data.session;
    {
        QPdfWriter writer(&file);
        writer.setResolution(300);
        writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait,
                                         QMarginsF(15, 15, 15, 15), QPageLayout::Millimeter));
        writer.setTitle(tr("SoftCPM session %1").arg(s.id));
        writer.setCreator(QStringLiteral("SoftCPM"));
        QPainter painter;
        if (!painter.begin(&writer)) {
            return fail(tr("%1: the PDF cannot be started").arg(path));
        }
        painter.setRenderHint(QPainter::Antialiasing, true);
        painter.setRenderHint(QPainter::TextAntialiasing, true);
        ReportLayout layout(writer, painter);

        const double durationS =
            s.metrics.value(QStringLiteral("duration_s"))
                .toDouble(s.endedAt.isValid() ? s.startedAt.msecsTo(s.endedAt) / 1000.0 : 0.0);
        layout.title(tr("SoftCPM session report"),
                     tr("Session %1 - %2 - %3")
                         .arg(s.id)
                         .arg(sessionStatusName(s.status), localTime(s.startedAt)));
        layout.heading(tr("Session"));
        QString device = s.device;
        if (s.simulation && !device.contains(QLatin1String("SIMULATION"))) {
            device += tr(" (SIMULATION)");
        }
        layout.grid({{tr("Status"), sessionStatusName(s.status)},
                     {tr("Started"), localTime(s.startedAt)},
                     {tr("Ended"), localTime(s.endedAt)},
                     {tr("Duration"), tr("%1 s").arg(number(durationS, 1))},
                     {tr("Samples"), QString::number(data.samples)},
                     {tr("Device"), device},
                     {tr("Station"), s.station},
                     {tr("User"), data.userName.isEmpty() ? data.userLogin
                                                          : QStringLiteral("%1 (%2)").arg(
                                                                data.userName, data.userLogin)},
                     {tr("Program version"), s.programVersion}},
                    2, 0.3);

        layout.heading(tr("Patient"));
        if (data.patient) {
            const Patient& p = *data.patient;
            layout.grid({{tr("Record number"), p.recordNumber},
                         {tr("Name"), p.name},
                         {tr("Born"), p.dateOfBirth.toString(Qt::ISODate)},
                         {tr("Joint"), p.joint},
                         {tr("Side"), p.side}},
                        3);
            if (!p.notes.isEmpty()) {
                layout.paragraph(tr("Notes: %1").arg(p.notes));
            }
        } else {
            layout.paragraph(tr("No patient: a simulation training session."));
        }

        layout.heading(tr("Prescription"));
        if (data.prescription) {
            const Prescription& p = *data.prescription;
            layout.grid({{tr("Range"),
                          tr("%1 .. %2 deg").arg(number(p.lowerDeg, 1), number(p.upperDeg, 1))},
                         {tr("Maximum speed"), tr("%1 deg/s").arg(number(p.maxSpeedDegPerS, 1))},
                         {tr("Session time"), tr("%1 min").arg(number(p.sessionMinutes, 0))},
                         {tr("Valid from"), p.validFrom.toString(Qt::ISODate)}},
                        2);
        } else {
            const QJsonObject& c = s.cpmSettings;
            layout.paragraph(
                tr("No prescription on record; the session's limits: %1 .. %2 deg, at most "
                   "%3 deg/s.")
                    .arg(jsonValueText(c.value(QStringLiteral("prescribed_lower_deg"))),
                         jsonValueText(c.value(QStringLiteral("prescribed_upper_deg"))),
                         jsonValueText(c.value(QStringLiteral("prescribed_max_speed_deg_per_s")))));
        }

        layout.heading(tr("Metrics"));
        layout.grid(pairsOf(s.metrics), 3);

        layout.heading(tr("CPM settings"));
        layout.grid(pairsOf(s.cpmSettings), 2, 0.7);

        layout.heading(
            tr("Controller %1%2")
                .arg(s.controllerKind, s.gainSetName.isEmpty()
                                           ? QString()
                                           : tr(" (gain set \"%1\")").arg(s.gainSetName)));
        layout.grid(pairsOf(s.gains), 2, 0.7);

        layout.newPage();
        layout.heading(tr("Tracking and pressures"));
        const double plotHeight = (layout.remaining() - layout.lineHeight() * 3) / 3.0;
        {
            QwtPlot plot;
            buildPlot(plot, tr("Angle and reference"), tr("angle (deg)"),
                      {{tr("reference"), &data.reference, QColor(120, 120, 120), true},
                       {tr("measured angle"), &data.angle, QColor(0, 90, 200), false}});
            layout.plot(plot, plotHeight);
        }
        {
            QwtPlot plot;
            buildPlot(plot, tr("Tracking error"), tr("error (deg)"),
                      {{tr("angle - reference"), &data.error, QColor(200, 40, 40), false}});
            layout.plot(plot, plotHeight);
        }
        {
            QwtPlot plot;
            buildPlot(plot, tr("Muscle pressures"), tr("pressure (bar)"),
                      {{tr("muscle A"), &data.pressureA, QColor(0, 140, 70), false},
                       {tr("muscle B"), &data.pressureB, QColor(200, 120, 0), false}});
            layout.plot(plot, plotHeight);
        }

        layout.newPage();
        layout.heading(tr("Events (%1)").arg(data.events.size()));
        std::vector<QStringList> rows;
        rows.reserve(data.events.size());
        for (const RecordedEvent& e : data.events) {
            const QString states = e.fromState == e.toState
                                       ? e.toState
                                       : QStringLiteral("%1 -> %2").arg(e.fromState, e.toState);
            rows.push_back({number(e.timeS, 3), e.kind,
                            e.cause == QLatin1String("none") ? QString() : e.cause, states,
                            number(e.value, 3), number(e.limit, 3), QString::number(e.channel),
                            e.detail});
        }
        layout.table({tr("time (s)"), tr("event"), tr("cause"), tr("state"), tr("value"),
                      tr("limit"), tr("channel"), tr("detail")},
                     {0.09, 0.15, 0.17, 0.17, 0.09, 0.09, 0.07, 0.17}, rows);
        painter.end();
    }
    if (!file.commit()) {
        return fail(tr("%1: cannot be written: %2").arg(path, file.errorString()));
    }
    return true;
}

bool writeSessionReportPdf(Database& db, qint64 sessionId, const QString& path, QString* error) {
    SessionReportData data;
    try {
        data = loadSessionReportData(db, sessionId);
    } catch (const RecordsError& e) {
        if (error != nullptr) {
            *error = e.message();
        }
        return false;
    }
    QCoreApplication* app = QCoreApplication::instance();
    if (app == nullptr || QThread::currentThread() == app->thread()) {
        return renderSessionReportPdf(data, path, error);
    }
    bool ok = false;
    QString renderError;
    QMetaObject::invokeMethod(
        app, [&] { ok = renderSessionReportPdf(data, path, &renderError); },
        Qt::BlockingQueuedConnection);
    if (!ok && error != nullptr) {
        *error = renderError;
    }
    return ok;
}

}  // namespace softcpm
