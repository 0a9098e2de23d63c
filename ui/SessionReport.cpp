#include "ui/SessionReport.h"

#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_renderer.h>
#include <qwt_text.h>

#include <QApplication>
#include <QBuffer>
#include <QCoreApplication>
#include <QFontMetricsF>
#include <QJsonArray>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QTextLayout>
#include <QThread>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>

#include "ui/FaultText.h"
#include "ui/records/PrivateFiles.h"
#include "ui/records/RecordStore.h"

namespace softcpm {

namespace {

/// The report's translation context, "SessionReport", for lupdate and QCoreApplication alike:
/// a free tr() here was read by lupdate as "softcpm" or "softcpm::ReportLayout" (where it was
/// called), so the German and Chinese reports stayed English.
struct ReportText {
    Q_DECLARE_TR_FUNCTIONS(SessionReport)
};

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

/// Text laid out in a width with wrapping at word boundaries (or anywhere inside a word that
/// is wider than the line), so no label or value is ever cut.
class WrappedText {
public:
    WrappedText(const QString& text, const QFont& font, QPaintDevice* device, double width)
        : m_layout(std::make_unique<QTextLayout>(text, font, device)) {
        QTextOption option;
        option.setWrapMode(QTextOption::WrapAtWordBoundaryOrAnywhere);
        m_layout->setTextOption(option);
        m_layout->beginLayout();
        for (QTextLine line = m_layout->createLine(); line.isValid();
             line = m_layout->createLine()) {
            line.setLineWidth(width);
            line.setPosition(QPointF(0, m_height));
            m_height += line.height();
        }
        m_layout->endLayout();
    }
    double height() const { return m_height; }
    void draw(QPainter& painter, QPointF topLeft) const { m_layout->draw(&painter, topLeft); }

private:
    std::unique_ptr<QTextLayout> m_layout;  ///< QTextLayout cannot be moved; the cell can
    double m_height = 0;
};

/// Lays the report out top to bottom on A4 pages, starting a new page when a block does not
/// fit. Every page carries a header (patient record number and name, session id and date) and
/// a footer ("Page N of M"); M comes from a first pass over the same layout. Coordinates are
/// device pixels of the PDF writer.
class ReportLayout {
public:
    ReportLayout(QPdfWriter& writer, QPainter& painter, QString headerLeft, QString headerRight,
                 int pageCount)
        : m_writer(writer),
          m_painter(painter),
          m_headerLeft(std::move(headerLeft)),
          m_headerRight(std::move(headerRight)),
          m_pageCount(pageCount) {
        m_base = QFont(QStringLiteral("DejaVu Sans"));
        m_base.setPointSizeF(9.5);
        m_small = m_base;
        m_small.setPointSizeF(8);
        const QSizeF size(painter.viewport().size());
        // Header band: two lines (a long name wraps) and a rule; footer band: one line.
        const double lh = QFontMetricsF(m_small, &m_writer).lineSpacing();
        const double top = lh * 2.9;
        const double bottom = lh * 1.8;
        m_page = QRectF(QPointF(0, top), QSizeF(size.width(), size.height() - top - bottom));
        m_footerY = size.height() - lh;
        startPage();
    }

    double width() const { return m_page.width(); }
    double lineHeight(double scale = 1.0) const {
        QFont f = m_base;
        f.setPointSizeF(m_base.pointSizeF() * scale);
        return QFontMetricsF(f, &m_writer).lineSpacing();
    }
    int pageNumber() const { return m_pageNumber; }

    void ensure(double height) {
        if (m_y + height > m_page.bottom() && m_y > m_page.top()) {
            newPage();
        }
    }
    void newPage() {
        drawFooter();
        m_writer.newPage();
        startPage();
    }

    void title(const QString& text, const QString& subtitle) {
        QFont f = m_base;
        f.setPointSizeF(17);
        f.setBold(true);
        m_painter.setPen(QColor(20, 40, 90));
        block(text, f, 0.0);
        QFont s = m_base;
        s.setPointSizeF(10);
        m_painter.setPen(Qt::black);
        block(subtitle, s, 0.4);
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

    void paragraph(const QString& text) { block(text, m_base, 0.3); }

    /// A paragraph in a tinted box with a coloured bar: the session's outcome on page 1.
    void notice(const QString& text, const QColor& colour) {
        QFont bold = m_base;
        bold.setPointSizeF(10.5);
        bold.setBold(true);
        const double pad = lineHeight() * 0.4;
        const WrappedText wrapped(text, bold, &m_writer, width() - 4 * pad);
        const double h = wrapped.height() + 2 * pad;
        ensure(h);
        m_painter.fillRect(QRectF(0, m_y, width(), h), colour.lighter(185));
        m_painter.fillRect(QRectF(0, m_y, pad, h), colour);
        m_painter.setPen(colour.darker(160));
        m_painter.setFont(bold);
        wrapped.draw(m_painter, QPointF(3 * pad, m_y + pad));
        m_painter.setPen(Qt::black);
        m_y += h + lineHeight() * 0.4;
    }

    /// Label/value pairs in @p columns columns, each label and value wrapped in its cell.
    void grid(const std::vector<std::pair<QString, QString>>& pairs, int columns,
              double labelFraction = 0.6) {
        if (pairs.empty()) {
            paragraph(ReportText::tr("(none)"));
            return;
        }
        const double lh = QFontMetricsF(m_base, &m_writer).lineSpacing();
        const double rowGap = lh * 0.15;
        const double columnWidth = width() / columns;
        const int rows = static_cast<int>((pairs.size() + columns - 1) / columns);
        const double gap = QFontMetricsF(m_base, &m_writer).averageCharWidth();
        const double labelWidth = columnWidth * labelFraction - gap;
        const double valueWidth = columnWidth * (1.0 - labelFraction) - gap;
        QFont bold = m_base;
        bold.setBold(true);
        for (int r = 0; r < rows; ++r) {
            std::vector<std::pair<WrappedText, WrappedText>> cells;
            cells.reserve(static_cast<std::size_t>(columns));
            std::vector<int> columnOf;
            double rowHeight = lh;
            for (int c = 0; c < columns; ++c) {
                const std::size_t i = static_cast<std::size_t>(c * rows + r);  // down, then across
                if (i >= pairs.size()) {
                    continue;
                }
                cells.emplace_back(WrappedText(pairs[i].first, m_base, &m_writer, labelWidth),
                                   WrappedText(pairs[i].second, bold, &m_writer, valueWidth));
                columnOf.push_back(c);
                rowHeight = std::max(
                    {rowHeight, cells.back().first.height(), cells.back().second.height()});
            }
            ensure(rowHeight + rowGap);
            for (std::size_t k = 0; k < cells.size(); ++k) {
                const double x = columnOf[k] * columnWidth;
                m_painter.setPen(QColor(80, 80, 80));
                cells[k].first.draw(m_painter, QPointF(x, m_y));
                m_painter.setPen(Qt::black);
                cells[k].second.draw(m_painter, QPointF(x + columnWidth * labelFraction, m_y));
            }
            m_y += rowHeight + rowGap;
        }
        m_y += lh * 0.3;
    }

    /// A table with a header row; @p widths are fractions of the page width. Cells wrap; the
    /// header row repeats on every page the table covers.
    void table(const QStringList& header, const std::vector<double>& widths,
               const std::vector<QStringList>& rows) {
        QFont bold = m_small;
        bold.setBold(true);
        const double pad = QFontMetricsF(m_small, &m_writer).averageCharWidth();
        const double lh = QFontMetricsF(m_small, &m_writer).lineSpacing();
        struct Row {
            std::vector<WrappedText> cells;
            double height = 0;
        };
        auto layoutRow = [&](const QStringList& cells, const QFont& font) {
            Row row;
            row.height = lh;
            for (int c = 0; c < cells.size() && c < static_cast<int>(widths.size()); ++c) {
                row.cells.emplace_back(cells[c], font, &m_writer,
                                       widths[static_cast<std::size_t>(c)] * width() - 2 * pad);
                row.height = std::max(row.height, row.cells.back().height());
            }
            row.height += lh * 0.2;
            return row;
        };
        auto paintRow = [&](const Row& row, bool shade) {
            if (shade) {
                m_painter.fillRect(QRectF(0, m_y, width(), row.height), QColor(238, 241, 247));
            }
            double x = 0;
            for (std::size_t c = 0; c < row.cells.size(); ++c) {
                row.cells[c].draw(m_painter, QPointF(x + pad, m_y + lh * 0.1));
                x += widths[c] * width();
            }
            m_y += row.height;
        };
        const Row headerRow = layoutRow(header, bold);
        ensure(headerRow.height + lh * 2);
        paintRow(headerRow, true);
        for (std::size_t r = 0; r < rows.size(); ++r) {
            const Row row = layoutRow(rows[r], m_small);
            if (m_y + row.height > m_page.bottom()) {
                newPage();
                paintRow(headerRow, true);
            }
            paintRow(row, r % 2 == 1);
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

    double remaining() const { return m_page.bottom() - m_y; }

    /// Draws the last page's footer; call once after the last block.
    void finish() { drawFooter(); }

private:
    void block(const QString& text, const QFont& font, double gapLines) {
        const WrappedText wrapped(text, font, &m_writer, width());
        ensure(wrapped.height());
        m_painter.setFont(font);
        wrapped.draw(m_painter, QPointF(0, m_y));
        m_y += wrapped.height() + QFontMetricsF(font, &m_writer).lineSpacing() * gapLines;
    }

    void startPage() {
        ++m_pageNumber;
        m_y = m_page.top();
        // Header: who and which session, on every page, so a loose page can be filed.
        m_painter.save();
        m_painter.setFont(m_small);
        m_painter.setPen(QColor(60, 60, 60));
        const double lh = QFontMetricsF(m_small, &m_writer).lineSpacing();
        const double half = width() / 2.0;
        const QFontMetricsF fm(m_small, &m_writer);
        // Both halves are short (a record number, a name, an id, a date); a name wider than
        // its half is wrapped to a second line, which the header band has room for.
        const WrappedText left(m_headerLeft, m_small, &m_writer, half - fm.averageCharWidth());
        left.draw(m_painter, QPointF(0, 0));
        m_painter.drawText(QRectF(half, 0, half, lh), Qt::AlignRight | Qt::AlignVCenter,
                           m_headerRight);
        m_painter.setPen(QPen(QColor(170, 170, 170), 1));
        const double rule = m_page.top() - lh * 0.45;
        m_painter.drawLine(QPointF(0, rule), QPointF(width(), rule));
        m_painter.restore();
    }

    void drawFooter() {
        m_painter.save();
        m_painter.setFont(m_small);
        m_painter.setPen(QColor(60, 60, 60));
        const double lh = QFontMetricsF(m_small, &m_writer).lineSpacing();
        m_painter.drawText(QRectF(0, m_footerY, width(), lh), Qt::AlignLeft | Qt::AlignVCenter,
                           ReportText::tr("SoftCPM session report"));
        const QString page =
            m_pageCount > 0 ? ReportText::tr("Page %1 of %2").arg(m_pageNumber).arg(m_pageCount)
                            : ReportText::tr("Page %1").arg(m_pageNumber);
        m_painter.drawText(QRectF(0, m_footerY, width(), lh), Qt::AlignRight | Qt::AlignVCenter,
                           page);
        m_painter.restore();
    }

    QPdfWriter& m_writer;
    QPainter& m_painter;
    QString m_headerLeft;
    QString m_headerRight;
    int m_pageCount;
    int m_pageNumber = 0;
    QRectF m_page;  ///< the content area between header and footer
    double m_footerY = 0;
    double m_y = 0;
    QFont m_base;
    QFont m_small;
};

struct CurveSpec {
    QString title;
    const ReportSeries* series;
    QColor color;
    bool dashed;
};

/// One QwtPlot with its curves; the plot owns and deletes the items.
void buildPlot(QwtPlot& plot, const QString& title, const QString& xLabel, const QString& yLabel,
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
    QwtText xt(xLabel);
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

/// A value with its unit, "12.3 °", "4 s"; "-" when not finite.
QString withUnit(double value, int decimals, const QString& unit) {
    if (!std::isfinite(value)) {
        return QStringLiteral("-");
    }
    const QString text = number(value, decimals);
    return unit.isEmpty() ? text : text + QChar(0x00A0) + unit;  // no break between them
}

/// Unit suffixes of snake_case keys (settings, gains), longest first, and how they read.
struct UnitSuffix {
    const char* suffix;
    const char* unit;
};
constexpr UnitSuffix kUnitSuffixes[] = {
    {"_deg_per_s2_per_bar", "°/s² per bar"},
    {"_bar_per_deg_s", "bar/(°·s)"},
    {"_bar_s_per_deg", "bar·s/°"},
    {"_bar_per_deg", "bar/°"},
    {"_s_per_deg", "s/°"},
    {"_deg_per_s2", "°/s²"},
    {"_deg_per_s", "°/s"},
    {"_deg_per_cycle", "°/cycle"},
    {"_per_deg", "1/°"},
    {"_per_s2", "1/s²"},
    {"_per_s", "1/s"},
    {"_deg", "°"},
    {"_bar", "bar"},
    {"_nm", "N·m"},
    {"_hz", "Hz"},
    {"_s", "s"},
};

/// "reverse_on_load_threshold_nm" -> {"Reverse on load threshold", "N·m"}: the key in words
/// (first letter capital) and the unit its suffix names (empty when none).
std::pair<QString, QString> keyInWords(const QString& key) {
    QString stem = key;
    QString unit;
    for (const UnitSuffix& u : kUnitSuffixes) {
        if (stem.endsWith(QLatin1String(u.suffix)) && stem.size() > int(qstrlen(u.suffix))) {
            stem.chop(int(qstrlen(u.suffix)));
            unit = QString::fromUtf8(u.unit);
            break;
        }
    }
    stem.replace(QLatin1Char('_'), QLatin1Char(' '));
    if (!stem.isEmpty()) {
        stem[0] = stem[0].toUpper();
    }
    return {stem, unit};
}

/// A JSON number with up to four significant decimals, trailing zeros dropped (a gain of
/// 0.0025 stays 0.0025, a speed of 10 stays 10).
QString compactNumber(double v) {
    if (!std::isfinite(v)) {
        return QStringLiteral("-");
    }
    if (v == std::floor(v) && std::abs(v) < 1e15) {
        return QLocale::c().toString(v, 'f', 0);
    }
    const double magnitude = std::abs(v);
    const int decimals = magnitude >= 100 ? 1 : magnitude >= 1 ? 3 : magnitude >= 0.01 ? 4 : 6;
    QString text = QLocale::c().toString(v, 'f', decimals);
    while (text.endsWith(QLatin1Char('0'))) {
        text.chop(1);
    }
    if (text.endsWith(QLatin1Char('.'))) {
        text.chop(1);
    }
    return text;
}

/// Every key of @p o in words with its value and unit (settings and gains).
std::vector<std::pair<QString, QString>> pairsInWords(const QJsonObject& o) {
    std::vector<std::pair<QString, QString>> pairs;
    for (auto it = o.begin(); it != o.end(); ++it) {
        const auto [label, unit] = keyInWords(it.key());
        QString value = it.value().isDouble() ? compactNumber(it.value().toDouble())
                                              : jsonValueText(it.value());
        if (it.value().isDouble() && !unit.isEmpty()) {
            value += QChar(0x00A0) + unit;
        }
        pairs.emplace_back(label, value);
    }
    return pairs;
}

/// The session metrics by their human names, with units and rounded to what they mean;
/// keys this table does not know are shown in words after the known ones.
std::vector<std::pair<QString, QString>> metricPairs(const QJsonObject& metrics) {
    struct Metric {
        const char* key;
        QString label;
        QString unit;
        int decimals;
    };
    const Metric known[] = {
        {"running_s", ReportText::tr("Time in motion"), QStringLiteral("s"), 1},
        {"cycles_done", ReportText::tr("Cycles completed"), QString(), 0},
        {"min_angle_deg", ReportText::tr("Smallest angle"), QStringLiteral("°"), 1},
        {"max_angle_deg", ReportText::tr("Largest angle"), QStringLiteral("°"), 1},
        {"range_reached_deg", ReportText::tr("Range of motion reached"), QStringLiteral("°"), 1},
        {"rms_error_deg", ReportText::tr("Tracking error (RMS)"), QStringLiteral("°"), 2},
        {"max_abs_error_deg", ReportText::tr("Largest tracking error"), QStringLiteral("°"), 2},
        {"peak_load_nm", ReportText::tr("Peak load torque"), QStringLiteral("N·m"), 2},
        {"mean_abs_load_nm", ReportText::tr("Mean load torque (absolute)"), QStringLiteral("N·m"),
         2},
        {"reverse_on_load_count", ReportText::tr("Reversals on load"), QString(), 0},
        {"patient_stops", ReportText::tr("Patient stops"), QString(), 0},
        {"faults", ReportText::tr("Faults"), QString(), 0},
        {"samples", ReportText::tr("Samples (1 kHz)"), QString(), 0},
    };
    std::vector<std::pair<QString, QString>> pairs;
    QJsonObject rest = metrics;
    rest.remove(QStringLiteral("duration_s"));  // the session block gives it, with its clock
    for (const Metric& m : known) {
        const QString key = QLatin1String(m.key);
        if (!metrics.contains(key)) {
            continue;
        }
        const QJsonValue v = metrics.value(key);
        pairs.emplace_back(m.label, v.isDouble() ? withUnit(v.toDouble(), m.decimals, m.unit)
                                                 : QStringLiteral("-"));
        rest.remove(key);
    }
    if (rest.contains(QStringLiteral("final_state"))) {
        pairs.emplace_back(ReportText::tr("Final state"),
                           rest.value(QStringLiteral("final_state")).toString());
        rest.remove(QStringLiteral("final_state"));
    }
    for (auto& pair : pairsInWords(rest)) {
        pairs.push_back(std::move(pair));
    }
    return pairs;
}

/// The event's value with the unit its kind carries: fault units from the supervisor, torque
/// for a reverse on load; empty when the event has no measurement.
QString eventValue(const RecordedEvent& e, double value) {
    if (!std::isfinite(value)) {
        return {};
    }
    QString unit;
    if (const std::optional<FaultKind> fault = faultKindFromName(e.cause)) {
        unit = faultValueUnit(*fault, e.channel);
    }
    if (e.kind == QLatin1String(eventKindName(EventKind::ReverseOnLoad))) {
        unit = QStringLiteral("N·m");
    }
    return withUnit(value, 3, unit);
}

/// Which step of its therapy plan the session was ("Plan step 4 of 10: range -20.0 ° to 35.0 °,
/// 10.0 °/s."), why the plan proposed it, and what the therapist changed; or that it had none.
QString planStepText(const SessionRecord& s) {
    if (!s.planStep) {
        return ReportText::tr("This session had no therapy plan.");
    }
    const PlanProposal& p = s.planStep->proposal;
    const auto settings = [](const PlanSettings& v) {
        return ReportText::tr("range %1 to %2, %3")
            .arg(withUnit(v.lowerDeg, 1, QStringLiteral("°")),
                 withUnit(v.upperDeg, 1, QStringLiteral("°")),
                 withUnit(v.speedDegPerS, 1, QStringLiteral("°/s")));
    };
    QString text =
        ReportText::tr("Plan step %1 of %2: %3.")
            .arg(QString::number(p.step), QString::number(p.steps), settings(p.settings));
    if (p.basis == QLatin1String("first")) {
        text += QLatin1Char(' ') +
                ReportText::tr("The first session of the plan (its start settings).");
    } else if (p.basis == QLatin1String("advance")) {
        text +=
            QLatin1Char(' ') +
            ReportText::tr("Widened from the range session %1 reached.").arg(p.basedOnSessionId);
    } else if (p.basis == QLatin1String("goal")) {
        text += QLatin1Char(' ') + ReportText::tr("The plan's goal, reached before.");
    } else if (p.basis == QLatin1String("hold")) {
        QStringList reasons;
        for (const QString& reason : p.holdReasons) {
            reasons << (reason == QLatin1String("reverse_on_load")
                            ? ReportText::tr("reverse on load")
                        : reason == QLatin1String("patient_stop")
                            ? ReportText::tr("a patient stop")
                            : ReportText::tr("it did not complete"));
        }
        text += QLatin1Char(' ') +
                ReportText::tr("Held at the settings of session %1 (%2).")
                    .arg(QString::number(p.basedOnSessionId), reasons.join(QLatin1String(", ")));
    }
    text += QLatin1Char(' ') +
            (s.planStep->changed()
                 ? ReportText::tr("The therapist changed the proposal: the session ran %1.")
                       .arg(settings(s.planStep->accepted))
                 : ReportText::tr("The therapist accepted the proposal."));
    return text;
}

/// The outcome in words for page 1: completed, stopped, interrupted, or aborted with the cause,
/// its session time and the measurement against its limit.
QString outcomeText(const SessionReportData& data, QColor* colour) {
    const SessionRecord& s = data.session;
    *colour = QColor(30, 120, 60);
    switch (s.status) {
        case SessionStatus::Completed:
            return ReportText::tr("Completed as planned.");
        case SessionStatus::Stopped:
            *colour = QColor(150, 110, 0);
            return ReportText::tr("Stopped before the plan was completed.");
        case SessionStatus::Interrupted:
            *colour = QColor(170, 80, 0);
            return ReportText::tr(
                "Interrupted: the program ended while the session was recorded; the record "
                "ends with the last samples saved.");
        case SessionStatus::Running:
            *colour = QColor(150, 110, 0);
            return ReportText::tr("Still running when this report was written.");
        case SessionStatus::Aborted:
            break;
    }
    *colour = QColor(180, 30, 30);
    const QString fault = QLatin1String(eventKindName(EventKind::Fault));
    for (const RecordedEvent& e : data.events) {
        if (e.kind != fault) {
            continue;
        }
        const std::optional<FaultKind> kind = faultKindFromName(e.cause);
        const QString cause = kind ? faultText(*kind) : e.cause;
        QString text =
            ReportText::tr("Aborted at %1 s of session time: %2.").arg(number(e.timeS, 1), cause);
        const QString value = eventValue(e, e.value);
        const QString limit = eventValue(e, e.limit);
        if (!value.isEmpty() && !limit.isEmpty()) {
            text += QLatin1Char(' ') + ReportText::tr("Measured %1, limit %2.").arg(value, limit);
        } else if (!value.isEmpty()) {
            text += QLatin1Char(' ') + ReportText::tr("Measured %1.").arg(value);
        }
        text += QLatin1Char(' ') + ReportText::tr("The machine went to the safe state.");
        return text;
    }
    return ReportText::tr("Aborted: the machine went to the safe state (no fault event recorded).");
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

namespace {

/// Paints every page of the report; returns the number of pages. @p pageCount is what the
/// footers say ("Page N of M"); 0 on the first, counting pass.
int paintReport(const SessionReportData& data, QPdfWriter& writer, QPainter& painter,
                int pageCount) {
    const SessionRecord& s = data.session;
    const QString date = s.startedAt.isValid()
                             ? s.startedAt.toUTC().toString(QStringLiteral("yyyy-MM-dd"))
                             : QStringLiteral("-");
    const QString who =
        data.patient
            ? ReportText::tr("Patient %1: %2").arg(data.patient->recordNumber, data.patient->name)
            : ReportText::tr("No patient (simulation training)");
    ReportLayout layout(writer, painter, who, ReportText::tr("Session %1, %2").arg(s.id).arg(date),
                        pageCount);

    const double sessionTimeS = s.metrics.value(QStringLiteral("duration_s")).toDouble(NAN);
    const double wallS =
        s.endedAt.isValid() ? s.startedAt.msecsTo(s.endedAt) / 1000.0 : std::nan("");
    layout.title(ReportText::tr("SoftCPM session report"),
                 ReportText::tr("Session %1, %2, started %3")
                     .arg(s.id)
                     .arg(sessionStatusName(s.status), localTime(s.startedAt)));
    QColor outcomeColour;
    layout.notice(outcomeText(data, &outcomeColour), outcomeColour);

    layout.heading(ReportText::tr("Session"));
    QString device = s.device;
    if (s.simulation && !device.contains(QLatin1String("SIMULATION"))) {
        device += ReportText::tr(" (SIMULATION)");
    }
    // A simulation runs faster than the clock: its own time and the wall clock differ, so
    // both are given, each labelled. On hardware the two agree.
    std::vector<std::pair<QString, QString>> session = {
        {ReportText::tr("Status"), sessionStatusName(s.status)},
        {ReportText::tr("Started (wall clock)"), localTime(s.startedAt)},
        {ReportText::tr("Ended (wall clock)"), localTime(s.endedAt)},
    };
    if (s.simulation) {
        session.emplace_back(ReportText::tr("Session time (simulated)"),
                             withUnit(sessionTimeS, 1, "s"));
        session.emplace_back(ReportText::tr("Wall-clock time"), withUnit(wallS, 1, "s"));
    } else {
        session.emplace_back(ReportText::tr("Duration (wall clock)"), withUnit(wallS, 1, "s"));
    }
    session.insert(
        session.end(),
        {{ReportText::tr("Samples"), QString::number(data.samples)},
         {ReportText::tr("Device"), device},
         {ReportText::tr("Station"), s.station},
         {ReportText::tr("User"),
          data.userName.isEmpty() ? data.userLogin
                                  : QStringLiteral("%1 (%2)").arg(data.userName, data.userLogin)},
         {ReportText::tr("Program version"), s.programVersion}});
    layout.grid(session, 1, 0.3);

    layout.heading(ReportText::tr("Patient"));
    if (data.patient) {
        const Patient& p = *data.patient;
        layout.grid({{ReportText::tr("Record number"), p.recordNumber},
                     {ReportText::tr("Name"), p.name},
                     {ReportText::tr("Date of birth"), p.dateOfBirth.toString(Qt::ISODate)},
                     {ReportText::tr("Joint"), p.joint},
                     {ReportText::tr("Side"), p.side}},
                    2, 0.3);
        if (!p.notes.isEmpty()) {
            layout.paragraph(ReportText::tr("Notes: %1").arg(p.notes));
        }
    } else {
        layout.paragraph(ReportText::tr("No patient: a simulation training session."));
    }

    layout.heading(ReportText::tr("Prescription"));
    if (data.prescription) {
        const Prescription& p = *data.prescription;
        layout.grid({{ReportText::tr("Range"),
                      ReportText::tr("%1 to %2")
                          .arg(withUnit(p.lowerDeg, 1, "°"), withUnit(p.upperDeg, 1, "°"))},
                     {ReportText::tr("Maximum speed"), withUnit(p.maxSpeedDegPerS, 1, "°/s")},
                     {ReportText::tr("Session time"), withUnit(p.sessionMinutes, 0, "min")},
                     {ReportText::tr("Valid from"), p.validFrom.toString(Qt::ISODate)}},
                    2, 0.4);
    } else {
        const QJsonObject& c = s.cpmSettings;
        auto degrees = [&](const char* key, const char* unit) {
            return withUnit(c.value(QLatin1String(key)).toDouble(NAN), 1, unit);
        };
        layout.paragraph(
            ReportText::tr("No prescription on record; the session's limits: %1 to %2, at most "
                           "%3.")
                .arg(degrees("prescribed_lower_deg", "°"), degrees("prescribed_upper_deg", "°"),
                     degrees("prescribed_max_speed_deg_per_s", "°/s")));
    }

    layout.heading(ReportText::tr("Therapy plan"));
    layout.paragraph(planStepText(s));

    layout.heading(ReportText::tr("Results"));
    layout.grid(metricPairs(s.metrics), 2, 0.55);

    layout.heading(ReportText::tr("CPM settings"));
    layout.grid(pairsInWords(s.cpmSettings), 2, 0.65);

    layout.heading(
        ReportText::tr("Controller %1%2")
            .arg(s.controllerKind, s.gainSetName.isEmpty()
                                       ? QString()
                                       : ReportText::tr(" (gain set \"%1\")").arg(s.gainSetName)));
    layout.grid(pairsInWords(s.gains), 2, 0.55);

    layout.newPage();
    layout.heading(ReportText::tr("Tracking and pressures"));
    const QString timeAxis = s.simulation ? ReportText::tr("session time, simulated (s)")
                                          : ReportText::tr("session time (s)");
    const double plotHeight = (layout.remaining() - layout.lineHeight() * 3) / 3.0;
    {
        QwtPlot plot;
        buildPlot(plot, ReportText::tr("Angle and reference"), timeAxis,
                  ReportText::tr("angle (°)"),
                  {{ReportText::tr("reference"), &data.reference, QColor(120, 120, 120), true},
                   {ReportText::tr("measured angle"), &data.angle, QColor(0, 90, 200), false}});
        layout.plot(plot, plotHeight);
    }
    {
        QwtPlot plot;
        buildPlot(plot, ReportText::tr("Tracking error"), timeAxis, ReportText::tr("error (°)"),
                  {{ReportText::tr("angle - reference"), &data.error, QColor(200, 40, 40), false}});
        layout.plot(plot, plotHeight);
    }
    {
        QwtPlot plot;
        buildPlot(plot, ReportText::tr("Muscle pressures"), timeAxis,
                  ReportText::tr("pressure (bar)"),
                  {{ReportText::tr("muscle A"), &data.pressureA, QColor(0, 140, 70), false},
                   {ReportText::tr("muscle B"), &data.pressureB, QColor(200, 120, 0), false}});
        layout.plot(plot, plotHeight);
    }

    layout.newPage();
    layout.heading(ReportText::tr("Events (%1)").arg(data.events.size()));
    std::vector<QStringList> rows;
    rows.reserve(data.events.size());
    for (const RecordedEvent& e : data.events) {
        const QString states = e.fromState == e.toState
                                   ? e.toState
                                   : QStringLiteral("%1 -> %2").arg(e.fromState, e.toState);
        const std::optional<FaultKind> fault = faultKindFromName(e.cause);
        const QString cause = e.cause == QLatin1String("none") ? QString()
                              : fault                          ? faultText(*fault)
                                                               : e.cause;
        rows.push_back({withUnit(e.timeS, 3, "s"), keyInWords(e.kind).first, cause, states,
                        eventValue(e, e.value), eventValue(e, e.limit), QString::number(e.channel),
                        e.detail});
    }
    layout.paragraph(s.simulation
                         ? ReportText::tr("Times are session time from the start, simulated "
                                          "(faster than the wall clock).")
                         : ReportText::tr("Times are session time from the start."));
    layout.table({ReportText::tr("time"), ReportText::tr("event"), ReportText::tr("cause"),
                  ReportText::tr("state"), ReportText::tr("value"), ReportText::tr("limit"),
                  ReportText::tr("ch."), ReportText::tr("detail")},
                 {0.1, 0.13, 0.22, 0.15, 0.1, 0.1, 0.05, 0.15}, rows);
    layout.finish();
    return layout.pageNumber();
}

void setUpWriter(QPdfWriter& writer, qint64 sessionId) {
    writer.setResolution(300);
    writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait,
                                     QMarginsF(15, 12, 15, 12), QPageLayout::Millimeter));
    writer.setTitle(ReportText::tr("SoftCPM session %1").arg(sessionId));
    writer.setCreator(QStringLiteral("SoftCPM"));
}

}  // namespace

bool renderSessionReportPdf(const SessionReportData& data, const QString& path, QString* error) {
    auto fail = [&](const QString& message) {
        if (error != nullptr) {
            *error = message;
        }
        return false;
    };
    if (qobject_cast<QApplication*>(QCoreApplication::instance()) == nullptr) {
        return fail(ReportText::tr("the PDF report needs a QApplication (Qwt plots are widgets)"));
    }
    // First pass into memory, only to learn the page count for the footers.
    int pageCount = 0;
    {
        QBuffer scratch;
        scratch.open(QIODevice::WriteOnly);
        QPdfWriter writer(&scratch);
        setUpWriter(writer, data.session.id);
        QPainter painter;
        if (!painter.begin(&writer)) {
            return fail(ReportText::tr("%1: the PDF cannot be started").arg(path));
        }
        pageCount = paintReport(data, writer, painter, 0);
        painter.end();
    }
    QSaveFile file(path);
    QString fileError;
    if (!openPrivateSaveFile(file, &fileError)) {  // patient data: owner-only
        return fail(fileError);
    }
    {
        QPdfWriter writer(&file);
        setUpWriter(writer, data.session.id);
        QPainter painter;
        if (!painter.begin(&writer)) {
            return fail(ReportText::tr("%1: the PDF cannot be started").arg(path));
        }
        painter.setRenderHint(QPainter::Antialiasing, true);
        painter.setRenderHint(QPainter::TextAntialiasing, true);
        paintReport(data, writer, painter, pageCount);
        painter.end();
    }
    if (!commitPrivateSaveFile(file, &fileError)) {
        return fail(fileError);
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
